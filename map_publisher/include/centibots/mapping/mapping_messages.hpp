#pragma once
// The radio messages of mapping besides the scan itself (scan_message.hpp): the
// map_publisher's acknowledgements, which let a mapper's uplink drop what was received
// (store-and-forward, issue 6), and a mapper's end of mapping. Claims and scans of one mapper
// reach the others through the map_publisher, which relays them (scan_relay in the process):
// every mapping frame is unicast, so no other base service hears traffic it has no use for.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "centibots/common/radio_kinds.hpp"

namespace centibots::mapping {

/// map_publisher -> mapper: these scans of yours are fused (or were already).
struct ScanAck {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingScanAck;
  static constexpr const char* kName = "MappingScanAck";
  std::uint32_t robot = 0;
  std::vector<std::uint32_t> sequences;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(ScanAck, robot, sequences)
};

/// mapper -> map_publisher, repeated until acknowledged: I have nothing left to explore (or
/// my budget is spent) and sent scans 0..scans_sent-1.
struct MapperDone {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingMapperDone;
  static constexpr const char* kName = "MappingMapperDone";
  std::uint32_t robot = 0;
  std::uint32_t scans_sent = 0;
  std::string reason;
  double stamp_s = 0.0;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(MapperDone, robot, scans_sent, reason, stamp_s)
};

/// map_publisher -> mapper: your end is recorded; `complete` once every scan you sent is
/// fused (until then the mapper keeps forwarding and asking).
struct MapperDoneAck {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingMapperDoneAck;
  static constexpr const char* kName = "MappingMapperDoneAck";
  std::uint32_t robot = 0;
  bool complete = false;
  /// mapping is over for the whole team (the map is final)
  bool mapping_over = false;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(MapperDoneAck, robot, complete, mapping_over)
};

}  // namespace centibots::mapping
