#include "centibots/twin/mission_config.hpp"

#include "centibots/world/command_center.hpp"

namespace centibots::twin {

MissionConfig read_mission_config(const YAML::Node& root, ConfigErrors& errors) {
  MissionConfig c;
  ConfigReader r(root["mission"], "mission", errors);
  r.get("map", c.map);
  if (const auto cc = r.raw("command_center"); cc && !cc.IsNull()) {
    ConfigReader cr(cc, "mission.command_center", errors);
    dispatch::Point2 p;
    cr.get("x_m", p.x_m);
    cr.get("y_m", p.y_m);
    c.command_center_m = p;
  }
  r.get("dispatchers", c.dispatchers);
  r.require(c.dispatchers >= 1 && c.dispatchers <= 50, "dispatchers", "must be in 1..50");
  r.get("robots", c.robots);
  r.require(!c.robots || *c.robots >= 1, "robots", "must be >= 1");
  r.get("wait_for_robots", c.wait_for_robots);
  r.require(!c.wait_for_robots || *c.wait_for_robots >= 1, "wait_for_robots", "must be >= 1");
  r.get("start_timeout_s", c.start_timeout_s);
  r.require(c.start_timeout_s >= 0, "start_timeout_s", "must be >= 0");
  r.get("protect", c.protect);
  r.get("protect_after_search", c.protect_after_search);
  r.get("guard_fraction", c.guard_fraction);
  r.require(c.guard_fraction > 0 && c.guard_fraction <= 1, "guard_fraction", "must be in (0, 1]");
  r.get("protect_hold_s", c.protect_hold_s);
  r.require(c.protect_hold_s >= 0, "protect_hold_s", "must be >= 0");
  r.get("max_sim_s", c.max_sim_s);
  r.require(c.max_sim_s > 0, "max_sim_s", "must be > 0");
  r.get("connectivity_wait_s", c.connectivity_wait_s);
  r.require(c.connectivity_wait_s > 0, "connectivity_wait_s", "must be > 0");
  r.get("report_carry_after_s", c.report_carry_after_s);
  r.require(c.report_carry_after_s >= 0, "report_carry_after_s", "must be >= 0 (0: off)");
  r.get("link_regain_after_s", c.link_regain_after_s);
  r.require(c.link_regain_after_s >= 0, "link_regain_after_s", "must be >= 0 (0: off)");
  r.get("link_post_hold_s", c.link_post_hold_s);
  r.require(c.link_post_hold_s >= 0, "link_post_hold_s", "must be >= 0");
  r.get("make_way_clearance_m", c.make_way_clearance_m);
  r.require(c.make_way_clearance_m >= 0 && c.make_way_clearance_m <= 5, "make_way_clearance_m",
            "must be in [0, 5] m (0: off)");
  r.get("record_dir", c.record_dir);
  r.get("mapping", c.mapping);
  c.failures = read_failures(r.raw("failures"), r.path_of("failures"), errors);
  return c;
}

std::string mission_map_file(const MissionConfig& config) {
  return config.map.value_or(std::string(CENTIBOTS_CONFIG_DIR) + "/buildings/office.yaml");
}

Expected<dispatch::Point2, std::string> mission_command_center(const MissionConfig& config,
                                                               const OccupancyGrid& grid) {
  if (config.command_center_m) {
    const auto c = grid.cell_at({config.command_center_m->x_m, config.command_center_m->y_m});
    if (!grid.is_free(c)) return unexpected(std::string("mission.command_center: not in free space"));
    return *config.command_center_m;
  }
  const auto p = world::most_open_point(grid);
  if (!p) return unexpected(std::string("the map has no free cell for the command center"));
  return dispatch::Point2{p->x(), p->y()};
}

}  // namespace centibots::twin
