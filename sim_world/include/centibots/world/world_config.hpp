#pragma once
// The world's own YAML subtree (`world:` in a mission config): clock, congestion, command
// center, charging, OOI, intruders, base stations and the radio medium.
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/config.hpp"
#include "centibots/world/radio_config.hpp"
#include "centibots/world/types.hpp"

namespace centibots::world {

struct ChargingConfig {
  /// The paper's robots did not recharge during a run; charging is an option to study it.
  bool enabled = false;
  /// robots whose centre is this close to the command center charge
  double radius_m = 1.5;
  /// A bench charger for 12 V packs (assumption).
  double power_w = 40.0;
};

struct OoiConfig {
  bool enabled = true;
  /// Both set: the OOI sits there. Both unset: seeded at random in reachable free space.
  std::optional<double> x_m;
  std::optional<double> y_m;
  /// The random OOI is placed where a disc of this radius (a Pioneer) can reach it.
  double clearance_m = 0.25;
};

/// Moving intruders for the protect stage: points that walk straight legs to random points
/// in line of sight. They are camera targets; robots do not collide with them.
struct IntruderConfig {
  int count = 0;
  /// a walking person (assumption)
  double speed_mps = 0.5;
  double clearance_m = 0.2;
  /// longest straight leg between turns
  double max_leg_m = 10.0;
};

/// A fixed radio at the command center (the base station services' radio).
struct BaseStationConfig {
  /// well above any robot id, so the two never collide (robots count from 0)
  NodeId id = 1000000;
  /// offset from the command center, metres
  double dx_m = 0.0;
  double dy_m = 0.0;
};

struct WorldConfig {
  /// Physics ticks per second of sim time (10 Hz: the rate ARIA robots report at).
  double physics_hz = 10.0;
  /// Robots are discs that block each other (traffic jams). false reproduces the paper's
  /// simulator, where "robots are transparent from one another" (section 4.1).
  bool congestion = true;
  /// Where the robots start and the base stations stand. Unset: the most open point of the
  /// map (largest clearance), which is deterministic.
  std::optional<double> command_center_x_m;
  std::optional<double> command_center_y_m;
  ChargingConfig charging;
  OoiConfig ooi;
  IntruderConfig intruders;
  std::vector<BaseStationConfig> base_stations{BaseStationConfig{}};
  RadioConfig radio;
};

void read_radio_config(ConfigReader& reader, RadioConfig& out);
void read_world_config(ConfigReader& reader, WorldConfig& out);
/// Appends every invalid field with its key path (prefixed by `path`) to `errors`.
void validate_world_config(const WorldConfig& config, const std::string& path,
                           ConfigErrors& errors);
/// The radio part of validate_world_config, for the services that model the radio too (the
/// dispatcher's link chains).
void validate_radio_config(const RadioConfig& config, const std::string& path, ConfigErrors& errors);

}  // namespace centibots::world
