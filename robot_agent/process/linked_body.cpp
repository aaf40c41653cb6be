#include "linked_body.hpp"

#include <cmath>

namespace centibots {

LinkedBody::LinkedBody(Participant& participant, int robot_id, bool want_laser) {
  BodyLink::Handlers h;
  h.on_camera = [this](const CameraSample& c) { on_camera(c); };
  if (want_laser) h.on_laser = [this](const LaserSample& l) { on_laser(l); };
  link_ = std::make_unique<BodyLink>(participant, robot_id, std::move(h), want_laser);
}

void LinkedBody::follow(const std::vector<Eigen::Vector2d>& waypoints_m) {
  std::vector<std::pair<double, double>> wp;
  wp.reserve(waypoints_m.size());
  for (const auto& p : waypoints_m) wp.emplace_back(p.x(), p.y());
  const auto seq = link_->follow(wp);
  std::lock_guard lock(mutex_);
  last_command_ = seq;
}

void LinkedBody::velocity(double v_mps, double w_radps) {
  const auto seq = link_->drive(v_mps, w_radps);
  std::lock_guard lock(mutex_);
  last_command_ = seq;
}

void LinkedBody::stop() {
  const auto seq = link_->stop();
  std::lock_guard lock(mutex_);
  last_command_ = seq;
}

robot::BodyState LinkedBody::state() const {
  robot::BodyState s;
  const auto b = link_->latest_state();
  if (!b) return s;
  s.odometry_pose = {b->x_m, b->y_m, b->yaw_rad};
  s.battery_level = b->battery_level;
  s.bumped = b->bumped;
  std::lock_guard lock(mutex_);
  // A state sent before sim_world saw our latest command says nothing about that command:
  // "done" from the previous path must not end the new one at once.
  s.waypoints_done = b->waypoints_done && b->last_command_sequence >= last_command_;
  return s;
}

std::vector<robot::Sighting> LinkedBody::camera() const {
  std::lock_guard lock(mutex_);
  std::vector<robot::Sighting> out;
  if (!camera_ || !camera_pose_) return out;
  // sim_world sends frames with detections; an old frame is not what the camera sees now.
  const auto now = link_->latest_state();
  if (now && camera_->stamp_s < now->stamp_s - kFreshCameraS) return out;
  const auto& p = *camera_pose_;
  for (const auto& d : camera_->detections) {
    const double a = p.yaw_rad + d.bearing_rad;
    out.push_back({d.target_id, d.is_ooi, d.bearing_rad,
                   Eigen::Vector2d(p.x_m + d.range_m * std::cos(a), p.y_m + d.range_m * std::sin(a))});
  }
  return out;
}

std::optional<LaserSample> LinkedBody::latest_laser() const {
  std::lock_guard lock(mutex_);
  return laser_;
}

void LinkedBody::on_laser(const LaserSample& scan) {
  std::lock_guard lock(mutex_);
  laser_ = scan;
}

void LinkedBody::on_camera(const CameraSample& frame) {
  const auto pose = link_->latest_state();
  std::lock_guard lock(mutex_);
  camera_ = frame;
  camera_pose_ = pose;
}

}  // namespace centibots
