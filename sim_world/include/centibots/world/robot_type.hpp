#pragma once
// Robot types: body, drive limits, sensors and battery, read from YAML (config/robots/*.yaml).
// The member initializers are an AmigoBot-like searcher, the bulk of the Centibots fleet
// (paper section 2: "97 ActiveMedia Amigobot robots ... a monocular camera"); pioneer2()
// is the mapper ("6 ActiveMedia P2-A2 Pioneer robots with laser range finders").
// Numbers without a datasheet behind them say so: they are modelling assumptions to tune.
#include <map>
#include <string>

#include "centibots/common/config.hpp"
#include "centibots/common/expected.hpp"

namespace centibots::world {

struct LaserConfig {
  bool enabled = false;
  /// SICK LMS200 (the Pioneer mapping laser): 181 beams over 180 deg at 1 deg resolution.
  int beam_count = 181;
  double fov_rad = M_PI;
  /// LMS200 in its 8 m / mm-resolution mode, the usual indoor mapping setting.
  double max_range_m = 8.0;
  /// LMS200 datasheet: about 10 mm standard deviation at indoor ranges.
  double range_noise_sigma_m = 0.01;
  /// An LMS200 behind the Pioneer's 38.4 kbaud serial link delivers about 5 scans/s.
  double rate_hz = 5.0;
};

struct CameraConfig {
  bool enabled = true;
  /// A typical webcam lens of the time (assumption: 60 deg horizontal).
  double fov_rad = M_PI / 3.0;
  /// How far a robot recognises the OOI in a low-resolution image (assumption).
  double max_range_m = 5.0;
  /// Frames analysed per second for the OOI (assumption; the search rotates slowly).
  double rate_hz = 2.0;
};

/// Odometry error grows with motion (Thrun et al., Probabilistic Robotics, sec. 5.4).
/// Zero sigmas give exact odometry; noise is opt-in so tests and the default mission are exact.
struct OdometryConfig {
  /// standard deviation of travelled distance per metre travelled, metres per metre
  double distance_sigma_per_m = 0.0;
  /// standard deviation of heading change per radian turned, radians per radian
  double yaw_sigma_per_rad = 0.0;
};

/// Energy model: a capacity drained by motion, turning, idling and radio bytes.
struct BatteryConfig {
  /// AmigoBot: one 12 V 2.1 Ah sealed lead-acid pack, 12 * 2.1 * 3600 J.
  double capacity_j = 90720.0;
  /// Electronics + onboard computer; chosen so that an idle AmigoBot lasts ~3 h, the vendor's
  /// quoted run time (assumption).
  double idle_w = 8.0;
  /// Motor energy per metre (assumption: ~5 W extra at 0.5 m/s).
  double drive_j_per_m = 10.0;
  /// Turning in place scrubs the wheels (assumption).
  double turn_j_per_rad = 2.0;
  /// 802.11b card: ~1.4 W transmitting at 11 Mbit/s = 1.375e6 B/s -> ~1e-6 J per byte.
  double radio_j_per_byte = 1.0e-6;
  /// charge at start, in [0, 1]
  double initial_level = 1.0;
};

struct RobotTypeConfig {
  std::string name = "amigobot";
  /// AmigoBot: ~28 cm wide body, modelled as a disc of radius 0.14 m.
  double radius_m = 0.14;
  /// AmigoBot datasheet: 0.75 m/s top speed.
  double max_speed_mps = 0.75;
  /// ARIA-style default translational acceleration (assumption: 0.5 m/s^2).
  double max_accel_mps2 = 0.5;
  /// ARIA-style default rotational velocity limit (assumption: 100 deg/s).
  double max_turn_rate_radps = 100.0 * M_PI / 180.0;
  /// ARIA-style default rotational acceleration (assumption: 100 deg/s^2).
  double max_angular_accel_radps2 = 100.0 * M_PI / 180.0;
  /// a waypoint counts as reached within this distance (about a quarter of a body)
  double waypoint_tolerance_m = 0.1;
  /// AmigoBot and Pioneer both carry front and rear bumper rings.
  bool has_bumper = true;
  LaserConfig laser;
  CameraConfig camera;
  OdometryConfig odometry;
  BatteryConfig battery;
};

/// The searcher: the member initializers.
RobotTypeConfig amigobot();
/// The mapper: Pioneer 2 with an LMS200 laser.
RobotTypeConfig pioneer2();

/// Reads a robot type mapping. An optional `base: amigobot|pioneer2` key picks the starting
/// values; every other key overrides one field.
void read_robot_type(ConfigReader& reader, RobotTypeConfig& out);
/// Appends every invalid field of `type` to `errors`, with `path` as key prefix.
void validate_robot_type(const RobotTypeConfig& type, const std::string& path,
                         ConfigErrors& errors);
/// The robot types a run knows: amigobot and pioneer2 built in, then `types` (a mapping of
/// type name to robot type, as under `sim_world.robot_types`) read over them and validated.
/// sim_world gives bodies these types; a robot's brain plans with its own type's radius.
std::map<std::string, RobotTypeConfig> read_robot_types(const YAML::Node& types, const std::string& path,
                                                        ConfigErrors& errors);
/// Loads and validates a robot type file; the error text names the file and each bad field.
Expected<RobotTypeConfig, std::string> load_robot_type_file(const std::string& path);

}  // namespace centibots::world
