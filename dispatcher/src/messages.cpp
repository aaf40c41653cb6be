#include "centibots/dispatch/messages.hpp"

namespace centibots::dispatch {

RobotId destination(const Outgoing& message) {
  return std::visit([](const auto& m) { return m.robot; }, message);
}

std::string_view to_string(RevokeReason reason) {
  switch (reason) {
    case RevokeReason::silent: return "silent";
    case RevokeReason::disowned: return "disowned";
    case RevokeReason::replanned: return "replanned";
    case RevokeReason::taken_over: return "taken over";
    case RevokeReason::done_by_other: return "done by another";
    case RevokeReason::reminder: return "reminder";
  }
  return "?";
}

}  // namespace centibots::dispatch
