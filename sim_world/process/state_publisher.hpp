#pragma once
// Body states leave the simulation thread: the loop posts each robot's newest state and a
// writer thread sends it. Under load a DDS write costs milliseconds (measured at 200 robot
// processes on 2 cores: 13 to 47 ms a write, most of it waiting for the CPU), and writing
// in the loop made the sim run at a fraction of real time while stepping took 0.3 % of it.
// A robot that has not been served yet gets only its newest state: a state is the latest
// odometry, battery and flags (waypoints_done, bumped are levels, the command sequence is a
// running acknowledgement), so skipping an older one loses nothing the newer one lacks.
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <thread>

#include "body_server.hpp"

namespace centibots {

class StatePublisher {
 public:
  explicit StatePublisher(BodyServer& bodies);
  ~StatePublisher();
  StatePublisher(const StatePublisher&) = delete;
  StatePublisher& operator=(const StatePublisher&) = delete;

  /// Queues `state` for its robot, replacing a queued older one.
  void post(const world::RobotState& state, double stamp_s, std::uint32_t last_command_sequence);
  /// States written, and states replaced by a newer one before they could be written.
  [[nodiscard]] std::uint64_t written() const;
  [[nodiscard]] std::uint64_t coalesced() const;

 private:
  struct Pending {
    world::RobotState state;
    double stamp_s = 0.0;
    std::uint32_t last_command_sequence = 0;
  };
  void run();

  BodyServer& bodies_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<world::RobotId, Pending> pending_;
  bool stop_ = false;
  std::uint64_t written_ = 0;
  std::uint64_t coalesced_ = 0;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace centibots
