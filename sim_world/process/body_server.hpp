#pragma once
// sim_world's end of body I/O: every robot's commands come in on one reader (queued for the
// simulation thread); each body's state, laser and camera go out on that robot's own topics
// (topics::receiver_topic), so a robot matches only its own body's writers.
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "centibots/services/participant.hpp"
#include "centibots/services/receiver_writers.hpp"
#include "centibots/world/world.hpp"
#include <centibots_idl/BodyPubSubTypes.h>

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

  /// Creates robot `robot_id`'s writers (at its hello), so its readers match before its
  /// first state goes out.
  void open(int robot_id, bool with_laser);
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
  /// The listener's reader: commands_ is not yet set when robots already send while
  /// create_datareader runs (the listener may fire before it returns).
  void on_data(dds::DataReader* commands);

  Participant& participant_;
  std::unique_ptr<Listener> listener_;
  dds::DataReader* commands_ = nullptr;
  ReceiverWriters<msg::BodyStatePubSubType> state_;
  ReceiverWriters<msg::LaserScanMsgPubSubType> laser_;
  ReceiverWriters<msg::CameraMsgPubSubType> camera_;
  dds::DataWriter* truth_ = nullptr;
  std::mutex mutex_;
  std::vector<BodyCommandIn> queue_;
  std::uint64_t malformed_ = 0;
};

}  // namespace centibots
