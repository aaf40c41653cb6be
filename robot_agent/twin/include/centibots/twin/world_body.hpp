#pragma once
// A robot's devices (robot::Drive, robot::Body) on a world::World body: the simulated
// implementation of the brain's device interfaces.
#include <algorithm>

#include "centibots/robot/devices.hpp"
#include "centibots/world/world.hpp"

namespace centibots::twin {

class WorldBody final : public robot::Drive, public robot::Body {
 public:
  WorldBody(world::World& world, world::RobotId id) : world_(world), id_(id) {}
  void follow(const std::vector<Eigen::Vector2d>& waypoints_m) override {
    world_.set_waypoints(id_, waypoints_m);
  }
  void velocity(double v_mps, double w_radps) override { world_.set_velocity(id_, {v_mps, w_radps}); }
  void stop() override { world_.stop(id_); }
  [[nodiscard]] robot::BodyState state() const override {
    robot::BodyState s;
    if (const auto r = world_.robot(id_)) {
      s.odometry_pose = {r->odometry_pose.x_m, r->odometry_pose.y_m, r->odometry_pose.yaw_rad};
      s.battery_level = battery_level();
      s.bumped = r->bumped;
      s.waypoints_done = r->waypoints_done;
    }
    return s;
  }
  /// The world's charge less what drain_to took (failure injection: the world's battery
  /// cannot be set, so the loss is kept here and the twin kills the robot when it reaches 0).
  [[nodiscard]] double battery_level() const {
    const auto r = world_.robot(id_);
    return r ? std::max(0.0, r->battery_level - drained_) : 0.0;
  }
  /// drain_battery: the charge drops to `level` (charge in [0, 1]) now.
  void drain_to(double level) { drained_ = std::max(drained_, drained_ + battery_level() - level); }
  [[nodiscard]] std::vector<robot::Sighting> camera() const override {
    std::vector<robot::Sighting> out;
    if (const auto* f = world_.latest_camera(id_)) {
      // Only this tick's frame: an old frame would be seen again at every step.
      if (f->stamp_s <= last_stamp_s_) return out;
      last_stamp_s_ = f->stamp_s;
      for (const auto& d : f->detections) out.push_back({d.target, d.is_ooi, d.bearing_rad, d.position_m});
    }
    return out;
  }

 private:
  world::World& world_;
  world::RobotId id_;
  mutable double last_stamp_s_ = -1.0;
  double drained_ = 0.0;
};

}  // namespace centibots::twin
