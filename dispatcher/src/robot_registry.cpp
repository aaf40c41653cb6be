#include "centibots/dispatch/robot_registry.hpp"

namespace centibots::dispatch {

RobotRecord& RobotRegistry::heard(RobotId robot, double now_s) {
  auto [it, inserted] = robots_.try_emplace(robot);
  RobotRecord& r = it->second;
  if (inserted) r.id = robot;
  r.last_heard_s = now_s;
  r.lost = false;
  return r;
}

void RobotRegistry::update(const RobotStatus& status, double now_s) {
  RobotRecord& r = heard(status.robot, now_s);
  r.position_m = status.position_m;
  r.battery = status.battery;
  r.task_status = status.task_status;
  r.has_position = true;
}

const RobotRecord* RobotRegistry::find(RobotId robot) const {
  auto it = robots_.find(robot);
  return it == robots_.end() ? nullptr : &it->second;
}

RobotRecord* RobotRegistry::find(RobotId robot) {
  auto it = robots_.find(robot);
  return it == robots_.end() ? nullptr : &it->second;
}

std::size_t RobotRegistry::active_count(double now_s, double window_s) const {
  std::size_t n = 0;
  for (const auto& [id, r] : robots_) n += (!r.lost && now_s - r.last_heard_s <= window_s) ? 1 : 0;
  return n;
}

std::size_t RobotRegistry::active_clients(double now_s, double window_s) const {
  std::size_t n = 0;
  for (const auto& [id, r] : robots_) {
    n += (r.client && !r.lost && now_s - r.last_heard_s <= window_s) ? 1 : 0;
  }
  return n;
}

}  // namespace centibots::dispatch
