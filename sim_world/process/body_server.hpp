#pragma once
// sim_world's end of body I/O: every robot's commands come in on one reader (queued for the
// simulation thread); each body's state, laser and camera go out keyed by robot id, and the
// robots' content filters make the writer send each robot only its own samples.
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "centibots/services/participant.hpp"
#include "centibots/world/world.hpp"

namespace centibots {

struct BodyCommandIn {
  enum class Kind { kHello, kVelocity, kWaypoints, kStop };
  Kind kind = Kind::kHello;
  int robot_id = 0;
  std::string robot_type;
  double v_mps = 0.0, w_radps = 0.0;
  std::vector<Eigen::Vector2d> waypoints_m;
  std::uint32_t sequence_number = 0;
};

class BodyServer {
 public:
  explicit BodyServer(Participant& participant);
  ~BodyServer();
  BodyServer(const BodyServer&) = delete;
  BodyServer& operator=(const BodyServer&) = delete;

  /// Commands received since the last call, in arrival order.
  std::vector<BodyCommandIn> take_commands();
  void publish_state(const world::RobotState& s, double stamp_s, std::uint32_t last_command_sequence);
  void publish_laser(int robot_id, const world::LaserScan& scan);
  void publish_camera(int robot_id, const world::CameraFrame& frame);
  void publish_ground_truth(const world::GroundTruth& truth, const std::optional<world::Target>& ooi);
  /// Someone (a monitor, a recorder) reads the ground truth: else it is not worth building.
  [[nodiscard]] bool ground_truth_wanted() const;
  [[nodiscard]] std::uint64_t malformed_commands() const { return malformed_; }

 private:
  class Listener;
  void on_data();

  Participant& participant_;
  std::unique_ptr<Listener> listener_;
  dds::DataReader* commands_ = nullptr;
  dds::DataWriter* state_ = nullptr;
  dds::DataWriter* laser_ = nullptr;
  dds::DataWriter* camera_ = nullptr;
  dds::DataWriter* truth_ = nullptr;
  std::mutex mutex_;
  std::vector<BodyCommandIn> queue_;
  std::uint64_t malformed_ = 0;
};

}  // namespace centibots
