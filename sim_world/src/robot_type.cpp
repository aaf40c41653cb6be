#include "centibots/world/robot_type.hpp"

#include <cmath>

namespace centibots::world {

RobotTypeConfig amigobot() { return RobotTypeConfig{}; }

RobotTypeConfig pioneer2() {
  RobotTypeConfig t;
  t.name = "pioneer2";
  t.radius_m = 0.25;       // Pioneer 2 body ~44 x 38 cm: circumscribed disc ~0.25 m
  t.max_speed_mps = 0.75;  // hardware tops near 1.6 m/s; mapping runs stay <= 0.75
  t.max_accel_mps2 = 0.3;  // ARIA p2dx parameter file: TransAccel 300 mm/s^2
  t.max_turn_rate_radps = 100.0 * M_PI / 180.0;  // ARIA p2dx: RotVelMax 100 deg/s
  t.max_angular_accel_radps2 = 100.0 * M_PI / 180.0;
  t.waypoint_tolerance_m = 0.15;
  t.laser.enabled = true;                            // the mappers carry the LMS200
  t.camera.enabled = false;                          // mappers do not search for the OOI
  t.battery.capacity_j = 3.0 * 12.0 * 7.2 * 3600.0;  // three 12 V 7.2 Ah packs
  t.battery.idle_w = 30.0;         // computer + LMS200 (~20 W); ~3 h idle (assumption)
  t.battery.drive_j_per_m = 25.0;  // a heavier body (assumption)
  t.battery.turn_j_per_rad = 5.0;
  return t;
}

namespace {

void read_laser(ConfigReader r, LaserConfig& l) {
  r.get("enabled", l.enabled);
  r.get("beam_count", l.beam_count);
  r.get("fov_rad", l.fov_rad);
  r.get("max_range_m", l.max_range_m);
  r.get("range_noise_sigma_m", l.range_noise_sigma_m);
  r.get("rate_hz", l.rate_hz);
}

void read_camera(ConfigReader r, CameraConfig& c) {
  r.get("enabled", c.enabled);
  r.get("fov_rad", c.fov_rad);
  r.get("max_range_m", c.max_range_m);
  r.get("rate_hz", c.rate_hz);
}

void read_battery(ConfigReader r, BatteryConfig& b) {
  r.get("capacity_j", b.capacity_j);
  r.get("idle_w", b.idle_w);
  r.get("drive_j_per_m", b.drive_j_per_m);
  r.get("turn_j_per_rad", b.turn_j_per_rad);
  r.get("radio_j_per_byte", b.radio_j_per_byte);
  r.get("initial_level", b.initial_level);
}

void positive(bool ok, const std::string& key, double v, ConfigErrors& e) {
  if (!ok) e.add(key, "must be > 0, got " + std::to_string(v));
}
void non_negative(double v, const std::string& key, ConfigErrors& e) {
  if (!(v >= 0.0)) e.add(key, "must be >= 0, got " + std::to_string(v));
}

}  // namespace

void read_robot_type(ConfigReader& r, RobotTypeConfig& out) {
  enum class Base { kAmigobot, kPioneer2 };
  Base base = out.name == "pioneer2" ? Base::kPioneer2 : Base::kAmigobot;
  r.get_enum("base", base, {{"amigobot", Base::kAmigobot}, {"pioneer2", Base::kPioneer2}});
  out = base == Base::kPioneer2 ? pioneer2() : amigobot();
  r.get("name", out.name);
  r.get("radius_m", out.radius_m);
  r.get("max_speed_mps", out.max_speed_mps);
  r.get("max_accel_mps2", out.max_accel_mps2);
  r.get("max_turn_rate_radps", out.max_turn_rate_radps);
  r.get("max_angular_accel_radps2", out.max_angular_accel_radps2);
  r.get("waypoint_tolerance_m", out.waypoint_tolerance_m);
  r.get("has_bumper", out.has_bumper);
  read_laser(r.child("laser"), out.laser);
  read_camera(r.child("camera"), out.camera);
  {
    ConfigReader o = r.child("odometry");
    o.get("distance_sigma_per_m", out.odometry.distance_sigma_per_m);
    o.get("yaw_sigma_per_rad", out.odometry.yaw_sigma_per_rad);
  }
  read_battery(r.child("battery"), out.battery);
}

void validate_robot_type(const RobotTypeConfig& t, const std::string& path, ConfigErrors& e) {
  const auto k = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (t.name.empty()) e.add(k("name"), "must not be empty");
  positive(t.radius_m > 0.0, k("radius_m"), t.radius_m, e);
  positive(t.max_speed_mps > 0.0, k("max_speed_mps"), t.max_speed_mps, e);
  positive(t.max_accel_mps2 > 0.0, k("max_accel_mps2"), t.max_accel_mps2, e);
  positive(t.max_turn_rate_radps > 0.0, k("max_turn_rate_radps"), t.max_turn_rate_radps, e);
  positive(t.max_angular_accel_radps2 > 0.0, k("max_angular_accel_radps2"),
           t.max_angular_accel_radps2, e);
  positive(t.waypoint_tolerance_m > 0.0, k("waypoint_tolerance_m"), t.waypoint_tolerance_m, e);
  if (t.laser.beam_count < 1) {
    e.add(k("laser.beam_count"), "must be >= 1, got " + std::to_string(t.laser.beam_count));
  }
  if (!(t.laser.fov_rad > 0.0 && t.laser.fov_rad <= 2.0 * M_PI)) {
    e.add(k("laser.fov_rad"), "must be in (0, 2*pi], got " + std::to_string(t.laser.fov_rad));
  }
  positive(t.laser.max_range_m > 0.0, k("laser.max_range_m"), t.laser.max_range_m, e);
  non_negative(t.laser.range_noise_sigma_m, k("laser.range_noise_sigma_m"), e);
  positive(t.laser.rate_hz > 0.0, k("laser.rate_hz"), t.laser.rate_hz, e);
  if (!(t.camera.fov_rad > 0.0 && t.camera.fov_rad <= 2.0 * M_PI)) {
    e.add(k("camera.fov_rad"), "must be in (0, 2*pi], got " + std::to_string(t.camera.fov_rad));
  }
  positive(t.camera.max_range_m > 0.0, k("camera.max_range_m"), t.camera.max_range_m, e);
  positive(t.camera.rate_hz > 0.0, k("camera.rate_hz"), t.camera.rate_hz, e);
  non_negative(t.odometry.distance_sigma_per_m, k("odometry.distance_sigma_per_m"), e);
  non_negative(t.odometry.yaw_sigma_per_rad, k("odometry.yaw_sigma_per_rad"), e);
  positive(t.battery.capacity_j > 0.0, k("battery.capacity_j"), t.battery.capacity_j, e);
  non_negative(t.battery.idle_w, k("battery.idle_w"), e);
  non_negative(t.battery.drive_j_per_m, k("battery.drive_j_per_m"), e);
  non_negative(t.battery.turn_j_per_rad, k("battery.turn_j_per_rad"), e);
  non_negative(t.battery.radio_j_per_byte, k("battery.radio_j_per_byte"), e);
  if (!(t.battery.initial_level >= 0.0 && t.battery.initial_level <= 1.0)) {
    e.add(k("battery.initial_level"),
          "must be in [0, 1], got " + std::to_string(t.battery.initial_level));
  }
}

std::map<std::string, RobotTypeConfig> read_robot_types(const YAML::Node& types, const std::string& path,
                                                        ConfigErrors& errors) {
  std::map<std::string, RobotTypeConfig> out{{"amigobot", amigobot()}, {"pioneer2", pioneer2()}};
  if (!types || types.IsNull()) return out;
  if (!types.IsMap()) {
    errors.add(path, "expected a mapping of type name to robot type");
    return out;
  }
  for (const auto& kv : types) {
    const auto name = kv.first.as<std::string>("");
    RobotTypeConfig t = out.contains(name) ? out[name] : amigobot();
    t.name = name;
    const std::string key = path + "." + name;
    {
      ConfigReader tr(kv.second, key, errors);
      read_robot_type(tr, t);
    }
    t.name = name;
    validate_robot_type(t, key, errors);
    out[name] = t;
  }
  return out;
}

Expected<RobotTypeConfig, std::string> load_robot_type_file(const std::string& path) {
  std::string error;
  const auto node = load_yaml_file(path, error);
  if (!node) return unexpected(error);
  RobotTypeConfig type;
  ConfigErrors errors;
  {
    ConfigReader reader(*node, "", errors);
    read_robot_type(reader, type);
  }
  validate_robot_type(type, "", errors);
  if (!errors.empty()) {
    std::string text;
    for (const auto& err : errors.all()) {
      text += (text.empty() ? "" : "\n") + path + ": " + err.path + ": " + err.message;
    }
    return unexpected(text);
  }
  return type;
}

}  // namespace centibots::world
