#pragma once
// The brain's devices (robot/devices.hpp) on the body link to sim_world: Drive sends body
// commands, Body reports the latest state and camera frame. Thread-safe: DDS listener threads
// write, the brain's thread reads.
#include <mutex>
#include <optional>

#include "centibots/robot/devices.hpp"
#include "centibots/services/body_link.hpp"

namespace centibots {

class LinkedBody final : public robot::Drive, public robot::Body {
 public:
  LinkedBody(Participant& participant, int robot_id, bool want_laser);

  void follow(const std::vector<Eigen::Vector2d>& waypoints_m) override;
  void velocity(double v_mps, double w_radps) override;
  void stop() override;
  [[nodiscard]] robot::BodyState state() const override;
  [[nodiscard]] std::vector<robot::Sighting> camera() const override;

  BodyLink& link() { return *link_; }
  [[nodiscard]] std::optional<BodyStateSample> latest() const { return link_->latest_state(); }
  /// The latest laser scan (mappers, want_laser), nullopt before the first.
  [[nodiscard]] std::optional<LaserSample> latest_laser() const;

 private:
  void on_camera(const CameraSample& frame);
  void on_laser(const LaserSample& scan);
  static constexpr double kFreshCameraS = 2.0;

  std::unique_ptr<BodyLink> link_;
  mutable std::mutex mutex_;
  std::optional<CameraSample> camera_;
  std::optional<LaserSample> laser_;
  std::optional<BodyStateSample> camera_pose_;  ///< where the robot was when the frame came
  std::uint32_t last_command_ = 0;
};

}  // namespace centibots
