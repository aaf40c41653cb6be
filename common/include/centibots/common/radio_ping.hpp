#pragma once
// A diagnostic radio message: who pinged whom, when. Used by scripted robots to probe the
// mesh (relays, partitions) and by tests.
#include <nlohmann/json.hpp>

#include "centibots/common/radio_kinds.hpp"

namespace centibots::radio {

struct Ping {
  static constexpr std::uint16_t kKind = kinds::kPing;
  static constexpr const char* kName = "Ping";
  int from = 0;
  std::uint32_t sequence = 0;
  double sent_s = 0.0;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Ping, from, sequence, sent_s)
};

}  // namespace centibots::radio
