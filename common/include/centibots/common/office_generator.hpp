#pragma once
// A seeded generator of office floors: horizontal corridors joined by vertical ones, strips
// of rooms along them (single rows against the outer walls, back-to-back rows between
// corridors), each room with a door to its corridor, some open-plan areas with wide openings,
// a few doors between neighbouring rooms, and clutter (desks, cabinets, desk islands).
// The default size is the paper's ~24,000 sq ft building (56 m x 40 m = 2,240 m²).
#include <cstdint>
#include <string>

#include "centibots/common/config.hpp"
#include "centibots/common/occupancy_grid.hpp"

namespace centibots {

struct OfficeGeneratorConfig {
  std::uint64_t seed = 1;
  double width_m = 56.0;   ///< inside the outer walls
  double height_m = 40.0;  ///< inside the outer walls
  double resolution_m = 0.1;
  double wall_thickness_m = 0.2;
  double corridor_width_m = 2.2;
  double door_width_m = 1.0;
  double room_depth_m = 6.0;  ///< nominal depth of one row of rooms
  double room_width_min_m = 3.0;
  double room_width_max_m = 6.5;
  double block_length_m = 18.0;  ///< nominal spacing of the vertical corridors
  /// chance that a block holds one open-plan area, in [0, 1]
  double open_area_probability = 0.45;
  /// chance of a door between two neighbouring rooms, in [0, 1]
  double connecting_door_probability = 0.15;
  int clutter_per_room_max = 3;
  double margin_m = 0.5;  ///< unknown border around the building
};

/// Reads the keys of `reader` into `config` (unknown keys are errors).
void read_config(ConfigReader& reader, OfficeGeneratorConfig& config);
/// Every problem with its key path under `path`.
void validate(const OfficeGeneratorConfig& config, const std::string& path, ConfigErrors& errors);

struct OfficeFloor {
  OccupancyGrid grid;  ///< interior lower-left corner at world (0, 0)
  int room_count = 0;
  int open_area_count = 0;
  int clutter_count = 0;
  double free_area_m2 = 0.0;
};

/// Deterministic in `config` (same seed, same floor). Free space is 4-connected: pockets
/// sealed off by clutter are filled in. Expects a validated config.
OfficeFloor generate_office(const OfficeGeneratorConfig& config);

}  // namespace centibots
