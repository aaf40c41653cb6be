// Motion of robot bodies against walls and each other (World::move_body).
#include <cmath>

#include "body.hpp"

namespace centibots::world {

bool World::disc_free(const Eigen::Vector2d& p, double r, std::size_t index,
                      std::optional<RobotId>* hit_robot, bool* hit_wall) const {
  // The moving body's hints are a cache only (they never change the answer).
  Body* self = index == kNoBody ? nullptr : bodies_[index].get();
  if (walls_->disc_overlaps_wall(p, r, self ? &self->wall_hint : nullptr)) {
    if (hit_wall) *hit_wall = true;
    return false;
  }
  if (!config_.congestion) return true;
  if (self && self->robot_hint != kNoBody) {
    const std::size_t k = self->robot_hint;
    const double rr = r + body_radius_m_[k];
    if ((body_position_m_[k] - p).squaredNorm() < rr * rr) {
      if (hit_robot) *hit_robot = body_id_[k];
      return false;
    }
  }
  const int hit = hash_->find_near(p, r + max_radius_m_, [&](int j) {
    const auto k = static_cast<std::size_t>(j);
    if (k == index) return false;
    const double rr = r + body_radius_m_[k];
    return (body_position_m_[k] - p).squaredNorm() < rr * rr;
  });
  if (hit < 0) return true;
  const auto k = static_cast<std::size_t>(hit);
  if (hit_robot) *hit_robot = body_id_[k];
  if (self) self->robot_hint = k;
  return false;
}

void World::move_body(std::size_t index) {
  Body& b = *bodies_[index];
  if (++b.heading_steps >= Body::kHeadingAnchorSteps) {
    b.heading = heading_of(b.pose);
    b.heading_steps = 0;
  }
  const Twist command = b.mode == Body::Mode::kWaypoints
                            ? b.follower.command(b.pose, b.heading, b.limits)
                            : b.command;
  b.velocity = limit_twist(command, b.velocity, b.limits, dt_s_);
  b.bumped = false;
  b.bumped_wall = false;
  b.bumped_robot.reset();
  const Pose2d before = b.pose;

  // Sub-steps keep each checked displacement within one radius. Crossing a wall (one cell or
  // thicker) or another disc between two checks would take more than two radii, so it cannot
  // happen; at most a wall corner grazes the disc mid-step by a few millimetres, unseen.
  const double travel = std::abs(b.velocity.v_mps) * dt_s_;
  // One sub-step is the common case: skip the ceil() and the division for it (same values).
  const int substeps =
      travel <= b.type.radius_m
          ? 1
          : std::max(1, static_cast<int>(std::ceil(travel / b.type.radius_m)));
  const double sub_dt = substeps == 1 ? dt_s_ : dt_s_ / substeps;
  for (int k = 0; k < substeps; ++k) {
    Eigen::Vector2d next_heading = b.heading;
    const Pose2d next = integrate_pose(b.pose, b.velocity, sub_dt, next_heading);
    std::optional<RobotId> hit_robot;
    bool hit_wall = false;
    // Turning in place never collides for a disc.
    const bool moves = next.x_m != b.pose.x_m || next.y_m != b.pose.y_m;
    if (!moves || disc_free(next.position(), b.type.radius_m, index, &hit_robot, &hit_wall)) {
      b.pose = next;
      b.heading = next_heading;
      continue;
    }
    // Blocked: go as far as possible along this sub-step (bisection on the translation; the
    // current position is free by the invariant). Turning never collides for a disc.
    const Eigen::Vector2d from = b.pose.position();
    const Eigen::Vector2d delta = next.position() - from;
    double lo = 0.0;
    double hi = 1.0;
    // A robot pressing against an obstacle cannot move at all: probe the first 1/64 first.
    constexpr double kFinest = 1.0 / 64.0;
    if (disc_free(from + kFinest * delta, b.type.radius_m, index, nullptr, nullptr)) {
      lo = kFinest;
    } else {
      hi = 0.0;
    }
    for (int it = 0; it < 6 && hi > 0.0; ++it) {  // to 1/64 of a sub-step
      const double mid = 0.5 * (lo + hi);
      if (disc_free(from + mid * delta, b.type.radius_m, index, nullptr, nullptr)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    b.pose.x_m = from.x() + lo * delta.x();
    b.pose.y_m = from.y() + lo * delta.y();
    b.pose.yaw_rad = next.yaw_rad;
    b.heading = next_heading;
    b.bumped = true;
    b.bumped_wall = hit_wall;
    b.bumped_robot = hit_robot;
    b.velocity.v_mps = 0.0;  // the wheels stall against the obstacle
    break;
  }
  hash_->move(static_cast<int>(index), b.pose.position());
  body_position_m_[index] = b.pose.position();
  b.odometry.update(before, b.pose, b.type.odometry,
                    Odometry::noisy(b.type.odometry) ? &b.odometry_rng() : nullptr);
  BatteryUsage usage;
  usage.distance_m = (b.pose.position() - before.position()).norm();
  usage.turned_rad = std::abs(wrap_angle(b.pose.yaw_rad - before.yaw_rad));
  usage.elapsed_s = dt_s_;
  b.battery.drain(usage);
  if (b.battery.empty()) die(b);
}

}  // namespace centibots::world
