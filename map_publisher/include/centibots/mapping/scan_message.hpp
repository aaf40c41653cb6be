#pragma once
// A laser scan on the radio (mapper -> map_publisher): who took it, its sequence number, the
// pose it was taken at (odometry when noise is configured, true pose otherwise) and the
// ranges in millimetres (uint16 keeps a 181-beam sweep near 400 bytes as MessagePack).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

#include "centibots/common/radio_kinds.hpp"

namespace centibots::mapping {

/// A scan's identity: the fusion keeps the ids it has fused, so a scan forwarded twice (or
/// replayed after a restart) is fused once.
struct ScanId {
  std::uint32_t robot = 0;
  std::uint32_t sequence = 0;
  friend bool operator==(const ScanId&, const ScanId&) = default;
  friend auto operator<=>(const ScanId&, const ScanId&) = default;
};

struct ScanMessage {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingScan;
  static constexpr const char* kName = "MappingScan";
  std::uint32_t robot = 0;
  std::uint32_t sequence = 0;
  double stamp_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double max_range_m = 0.0;
  /// a range of 0 is no reading (a beam the mapper masked: teammate_mask.hpp); fused as nothing
  std::vector<std::uint16_t> ranges_mm;
  static constexpr std::uint16_t kNoReadingMm = 0;
  [[nodiscard]] ScanId id() const { return {robot, sequence}; }
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(ScanMessage, robot, sequence, stamp_s, x_m, y_m, yaw_rad,
                                 angle_min_rad, angle_increment_rad, max_range_m, ranges_mm)
};

/// A mapper's claim on a frontier, broadcast so the others discount it (Burgard et al. 2005).
struct FrontierClaim {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingFrontierClaim;
  static constexpr const char* kName = "MappingFrontierClaim";
  std::uint32_t robot = 0;
  double goal_x_m = 0.0;
  double goal_y_m = 0.0;
  double stamp_s = 0.0;
  /// the claimer's travel cost to the goal when it claimed it (planner metres); a mapper
  /// closer to that frontier takes it over (MapperBehaviour::decide). 0, the default of a
  /// claim without it, keeps the frontier the claimer's.
  double cost_m = 0.0;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE_WITH_DEFAULT(FrontierClaim, robot, goal_x_m, goal_y_m, stamp_s,
                                              cost_m)
};

/// Ranges in metres to the wire's millimetres (clamped to the uint16 range).
std::vector<std::uint16_t> ranges_to_mm(const std::vector<float>& ranges_m);

}  // namespace centibots::mapping
