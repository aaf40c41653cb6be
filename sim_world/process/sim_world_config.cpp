#include "sim_world_config.hpp"

namespace centibots {

SimWorldConfig read_sim_world_config(const YAML::Node& root, ConfigErrors& errors) {
  SimWorldConfig c;
  ConfigReader r(root["sim_world"], "sim_world", errors);
  r.get("map", c.map);
  {
    auto w = r.child("world");
    world::read_world_config(w, c.world);
  }
  world::validate_world_config(c.world, "sim_world.world", errors);
  c.robot_types = world::read_robot_types(r.raw("robot_types"), "sim_world.robot_types", errors);
  r.get("real_time_factor", c.real_time_factor);
  r.get("as_fast_as_possible", c.as_fast_as_possible);
  r.get("state_period_s", c.state_period_s);
  r.get("state_min_wall_period_s", c.state_min_wall_period_s);
  r.get("state_still_period_s", c.state_still_period_s);
  r.get("clock_period_wall_s", c.clock_period_wall_s);
  r.get("ground_truth_period_s", c.ground_truth_period_s);
  r.get("ground_truth_min_wall_period_s", c.ground_truth_min_wall_period_s);
  r.get("stats_log_period_s", c.stats_log_period_s);
  r.get("stats_log_min_wall_period_s", c.stats_log_min_wall_period_s);
  r.get("start_within_m", c.start_within_m);
  if (const auto poses = r.raw("start_poses")) {
    if (!poses.IsSequence()) {
      errors.add("sim_world.start_poses", "expected a list of {robot_id, x_m, y_m, yaw_rad}");
    } else {
      for (std::size_t i = 0; i < poses.size(); ++i) {
        StartPose p;
        ConfigReader pr(poses[i], "sim_world.start_poses[" + std::to_string(i) + "]", errors);
        pr.get("robot_id", p.robot_id);
        pr.get("x_m", p.x_m);
        pr.get("y_m", p.y_m);
        pr.get("yaw_rad", p.yaw_rad);
        c.start_poses.push_back(p);
      }
    }
  }
  r.require(c.real_time_factor > 0, "real_time_factor", "must be > 0, got " + std::to_string(c.real_time_factor));
  r.require(c.state_period_s > 0, "state_period_s", "must be > 0");
  r.require(c.state_min_wall_period_s >= 0, "state_min_wall_period_s", "must be >= 0");
  r.require(c.state_still_period_s >= c.state_period_s, "state_still_period_s", "must be >= state_period_s");
  r.require(c.clock_period_wall_s > 0, "clock_period_wall_s", "must be > 0");
  r.require(c.ground_truth_period_s > 0, "ground_truth_period_s", "must be > 0");
  r.require(c.ground_truth_min_wall_period_s >= 0, "ground_truth_min_wall_period_s", "must be >= 0");
  r.require(c.stats_log_period_s > 0, "stats_log_period_s", "must be > 0");
  r.require(c.stats_log_min_wall_period_s >= 0, "stats_log_min_wall_period_s", "must be >= 0");
  r.require(c.start_within_m > 0, "start_within_m", "must be > 0");
  return c;
}

}  // namespace centibots
