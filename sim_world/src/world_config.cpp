#include "centibots/world/world_config.hpp"

#include <cmath>
#include <set>

namespace centibots::world {

namespace {
std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
void check(bool ok, ConfigErrors& e, const std::string& key, const std::string& what, double v) {
  if (!ok) e.add(key, what + ", got " + std::to_string(v));
}
}  // namespace

void read_radio_config(ConfigReader& r, RadioConfig& c) {
  r.get("range_m", c.range_m);
  r.get("range_loss_per_wall_m", c.range_loss_per_wall_m);
  // max_walls: ~ means "no cap" (the default is a cap, so null must be able to clear it).
  if (const YAML::Node mw = r.raw("max_walls")) {
    if (mw.IsNull()) {
      c.max_walls.reset();
    } else {
      try {
        c.max_walls = mw.as<int>();
      } catch (const YAML::Exception&) {
        r.errors().add(r.path_of("max_walls"), "expected an integer or ~, got '" +
                                                   (mw.IsScalar() ? mw.Scalar() : "?") + "'");
      }
    }
  }
  r.get("cell_size_m", c.cell_size_m);
  r.get("connectivity_period_s", c.connectivity_period_s);
  r.get("latency_per_hop_s", c.latency_per_hop_s);
  r.get("capacity_bytes_per_s", c.capacity_bytes_per_s);
  r.get("overhead_bytes", c.overhead_bytes);
  r.get("max_queue_delay_s", c.max_queue_delay_s);
  r.get("loss_probability_per_hop", c.loss_probability_per_hop);
  r.get("max_payload_bytes", c.max_payload_bytes);
}

void read_world_config(ConfigReader& r, WorldConfig& c) {
  r.get("physics_hz", c.physics_hz);
  r.get("congestion", c.congestion);
  r.get("command_center_x_m", c.command_center_x_m);
  r.get("command_center_y_m", c.command_center_y_m);
  {
    ConfigReader ch = r.child("charging");
    ch.get("enabled", c.charging.enabled);
    ch.get("radius_m", c.charging.radius_m);
    ch.get("power_w", c.charging.power_w);
  }
  {
    ConfigReader o = r.child("ooi");
    o.get("enabled", c.ooi.enabled);
    o.get("x_m", c.ooi.x_m);
    o.get("y_m", c.ooi.y_m);
    o.get("clearance_m", c.ooi.clearance_m);
  }
  {
    ConfigReader i = r.child("intruders");
    i.get("count", c.intruders.count);
    i.get("speed_mps", c.intruders.speed_mps);
    i.get("clearance_m", c.intruders.clearance_m);
    i.get("max_leg_m", c.intruders.max_leg_m);
  }
  if (const YAML::Node list = r.raw("base_stations")) {
    if (!list.IsSequence()) {
      r.errors().add(r.path_of("base_stations"), "expected a list of {id, dx_m, dy_m}");
    } else {
      c.base_stations.clear();
      for (std::size_t k = 0; k < list.size(); ++k) {
        BaseStationConfig b;
        ConfigReader br(list[k], r.path_of("base_stations") + "[" + std::to_string(k) + "]",
                        r.errors());
        br.get("id", b.id);
        br.get("dx_m", b.dx_m);
        br.get("dy_m", b.dy_m);
        c.base_stations.push_back(b);
      }
    }
  }
  ConfigReader radio = r.child("radio");
  read_radio_config(radio, c.radio);
}

void validate_world_config(const WorldConfig& c, const std::string& p, ConfigErrors& e) {
  check(c.physics_hz > 0.0, e, join(p, "physics_hz"), "must be > 0", c.physics_hz);
  if (c.command_center_x_m.has_value() != c.command_center_y_m.has_value()) {
    e.add(join(p, "command_center_x_m"), "command_center_x_m and command_center_y_m go together");
  }
  check(c.charging.radius_m > 0.0, e, join(p, "charging.radius_m"), "must be > 0",
        c.charging.radius_m);
  check(c.charging.power_w >= 0.0, e, join(p, "charging.power_w"), "must be >= 0",
        c.charging.power_w);
  if (c.ooi.x_m.has_value() != c.ooi.y_m.has_value()) {
    e.add(join(p, "ooi.x_m"), "ooi.x_m and ooi.y_m go together");
  }
  check(c.ooi.clearance_m >= 0.0, e, join(p, "ooi.clearance_m"), "must be >= 0", c.ooi.clearance_m);
  check(c.intruders.count >= 0, e, join(p, "intruders.count"), "must be >= 0", c.intruders.count);
  check(c.intruders.speed_mps >= 0.0, e, join(p, "intruders.speed_mps"), "must be >= 0",
        c.intruders.speed_mps);
  check(c.intruders.clearance_m >= 0.0, e, join(p, "intruders.clearance_m"), "must be >= 0",
        c.intruders.clearance_m);
  check(c.intruders.max_leg_m > 0.0, e, join(p, "intruders.max_leg_m"), "must be > 0",
        c.intruders.max_leg_m);
  std::set<NodeId> ids;
  for (std::size_t k = 0; k < c.base_stations.size(); ++k) {
    if (!ids.insert(c.base_stations[k].id).second) {
      e.add(join(p, "base_stations[" + std::to_string(k) + "].id"),
            "id " + std::to_string(c.base_stations[k].id) + " used twice");
    }
  }
  validate_radio_config(c.radio, join(p, "radio"), e);
}

void validate_radio_config(const RadioConfig& r, const std::string& rp, ConfigErrors& e) {
  check(r.range_m > 0.0, e, join(rp, "range_m"), "must be > 0", r.range_m);
  check(r.range_loss_per_wall_m >= 0.0, e, join(rp, "range_loss_per_wall_m"), "must be >= 0",
        r.range_loss_per_wall_m);
  if (r.max_walls && *r.max_walls < 0) {
    e.add(join(rp, "max_walls"), "must be >= 0, got " + std::to_string(*r.max_walls));
  }
  check(r.cell_size_m > 0.0 && r.cell_size_m * M_SQRT2 <= r.range_m, e, join(rp, "cell_size_m"),
        "must be > 0 and <= range_m / sqrt(2)", r.cell_size_m);
  check(r.connectivity_period_s > 0.0, e, join(rp, "connectivity_period_s"), "must be > 0",
        r.connectivity_period_s);
  check(r.latency_per_hop_s >= 0.0, e, join(rp, "latency_per_hop_s"), "must be >= 0",
        r.latency_per_hop_s);
  check(r.capacity_bytes_per_s > 0.0, e, join(rp, "capacity_bytes_per_s"), "must be > 0",
        r.capacity_bytes_per_s);
  check(r.max_queue_delay_s >= 0.0, e, join(rp, "max_queue_delay_s"), "must be >= 0",
        r.max_queue_delay_s);
  check(r.loss_probability_per_hop >= 0.0 && r.loss_probability_per_hop <= 1.0, e,
        join(rp, "loss_probability_per_hop"), "must be in [0, 1]", r.loss_probability_per_hop);
}

}  // namespace centibots::world
