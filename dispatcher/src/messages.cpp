#include "centibots/dispatch/messages.hpp"

namespace centibots::dispatch {

RobotId destination(const Outgoing& message) {
  return std::visit([](const auto& m) { return m.robot; }, message);
}

}  // namespace centibots::dispatch
