#pragma once
// The sim_world process's loop: applies body commands and radio frames, steps the world,
// publishes what the bodies sense, paces to the real-time factor and publishes the clock.
// The clock obeys control requests (pause, resume, a new real-time factor) from the
// sim-control topic, e.g. `centibots_sim_control pause`.
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "body_server.hpp"
#include "phase_timer.hpp"
#include "centibots/common/newest_per_key_writer.hpp"
#include "centibots/services/dds_clock.hpp"
#include "centibots/services/process.hpp"
#include "radio_relay.hpp"
#include "sim_world_config.hpp"

namespace centibots {

class SimLoop {
 public:
  SimLoop(ProcessContext& ctx, SimWorldConfig config, std::unique_ptr<world::World> world);
  /// Runs until the process is asked to stop.
  void run();
  /// A robot process left the registry (killed or stopped): its body stops, its radio dies.
  /// `local_pid`: set when only its lease expired and the process runs on this host; the
  /// body then stays while that pid lives (a starved process misses heartbeats, it is not
  /// dead) and dies when the pid does.
  void on_robot_gone(int robot_id, std::optional<int> local_pid = std::nullopt);
  /// A robot process (re)joined the registry: no longer a suspect.
  void on_robot_joined(int robot_id);

 private:
  struct BodyBook {
    double next_state_s = 0.0;
    std::uint32_t last_command = 0;
    double last_laser_s = -1.0;
    double last_camera_s = -1.0;
    bool last_done = true;
    bool last_alive = true;
    bool last_bumped = false;
    world::Pose2d last_pose{};  ///< odometry pose of the last state sent
    std::chrono::steady_clock::time_point last_publish_wall{};
  };
  using Steady = std::chrono::steady_clock;
  void apply(const BodyCommandIn& c);
  /// Returns true when the clock changed state (so it is published at once).
  bool apply_control(const SimControlCommand& c);
  std::deque<SimControlCommand> take_controls();
  /// Pacing restarts from here after a resume or a new factor.
  void reanchor_pacing();
  void publish_bodies(bool force_all);
  void log_stats();

  ProcessContext& ctx_;
  SimWorldConfig config_;
  std::unique_ptr<world::World> world_;
  BodyServer bodies_;
  /// A robot's newest state, written off the loop's thread (newest_per_key_writer.hpp).
  struct OutgoingState {
    world::RobotState state;
    double stamp_s = 0.0;
    std::uint32_t last_command_sequence = 0;
  };
  NewestPerKeyWriter<world::RobotId, OutgoingState> states_{
      [this](world::RobotId, const OutgoingState& s) {
        bodies_.publish_state(s.state, s.stamp_s, s.last_command_sequence);
      }};
  RadioRelay relay_;
  SimClockPublisher clock_;
  /// The clock too: only its newest sample matters (the topic keeps one).
  NewestPerKeyWriter<int, SimClockSample> clock_writer_{[this](int, const SimClockSample& s) {
    clock_.publish(s.sim_time_s, s.real_time_factor, s.target_factor, s.paused, s.tick);
  }};
  std::map<int, BodyBook> books_;
  PhaseTimer phases_;
  void handle_departures();
  std::mutex gone_mutex_;
  std::deque<std::pair<int, std::optional<int>>> gone_;
  /// Robots whose lease expired while their process still ran: robot id -> pid.
  std::map<int, int> suspects_;
  Steady::time_point next_suspect_check_ = Steady::now();
  double next_truth_s_ = 0.0;
  Steady::time_point last_truth_wall_{};
  double next_stats_s_ = 0.0;
  Steady::time_point last_stats_wall_{};
  Steady::time_point pace_wall0_ = Steady::now();
  double pace_sim0_ = 0.0;
  // Control requests arrive on a DDS listener thread; the loop applies them.
  std::mutex control_mutex_;
  std::deque<SimControlCommand> controls_;
  SimControlReceiver control_;  // last: its listener uses the queue above
};

}  // namespace centibots
