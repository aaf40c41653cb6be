#pragma once
// The sim_world process's loop: applies body commands and radio frames, steps the world,
// publishes what the bodies sense, paces to the real-time factor and publishes the clock.
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>

#include "body_server.hpp"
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
  void on_robot_gone(int robot_id);

 private:
  struct BodyBook {
    double next_state_s = 0.0;
    std::uint32_t last_command = 0;
    double last_laser_s = -1.0;
    double last_camera_s = -1.0;
    bool last_done = true;
    bool last_alive = true;
    bool last_bumped = false;
    std::chrono::steady_clock::time_point last_publish_wall{};
  };
  void apply(const BodyCommandIn& c);
  void publish_bodies(bool force_all);
  void log_stats();

  ProcessContext& ctx_;
  SimWorldConfig config_;
  std::unique_ptr<world::World> world_;
  BodyServer bodies_;
  RadioRelay relay_;
  SimClockPublisher clock_;
  std::map<int, BodyBook> books_;
  std::mutex gone_mutex_;
  std::deque<int> gone_;
  double next_truth_s_ = 0.0;
  double next_stats_s_ = 0.0;
};

}  // namespace centibots
