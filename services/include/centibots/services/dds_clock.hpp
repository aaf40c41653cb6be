#pragma once
// The sim clock on DDS: sim_world publishes it; every other process follows it.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "centibots/common/clock.hpp"
#include "centibots/services/participant.hpp"
#include "centibots/services/topic_names.hpp"

namespace centibots {

enum class ClockSource { kAuto, kWall, kSim };

/// The process's clock: wall time, or sim time followed from the clock topic.
class ProcessClock {
 public:
  ProcessClock(Participant& participant, ClockSource source);
  ~ProcessClock();
  ProcessClock(const ProcessClock&) = delete;
  ProcessClock& operator=(const ProcessClock&) = delete;
  Clock& clock() { return *clock_; }

 private:
  class Listener;
  Participant& participant_;
  std::unique_ptr<Clock> clock_;
  SimClockFollower* follower_ = nullptr;
  std::unique_ptr<Listener> listener_;
  dds::DataReader* reader_ = nullptr;
};

class SimClockPublisher {
 public:
  explicit SimClockPublisher(Participant& participant);
  ~SimClockPublisher();
  SimClockPublisher(const SimClockPublisher&) = delete;
  SimClockPublisher& operator=(const SimClockPublisher&) = delete;
  void publish(double sim_time_s, double real_time_factor, double target_factor, bool paused,
               unsigned long long tick);

 private:
  Participant& participant_;
  dds::DataWriter* writer_ = nullptr;
};

/// One clock sample as published (for tools and tests; processes keep time with ProcessClock).
struct SimClockSample {
  double sim_time_s = 0.0;
  double real_time_factor = 0.0;  ///< measured
  double target_factor = 0.0;     ///< requested; < 0 means as fast as possible
  bool paused = false;
  std::uint64_t tick = 0;
};

/// Keeps the latest clock sample and counts the samples received.
class SimClockWatcher {
 public:
  explicit SimClockWatcher(Participant& participant);
  ~SimClockWatcher();
  SimClockWatcher(const SimClockWatcher&) = delete;
  SimClockWatcher& operator=(const SimClockWatcher&) = delete;
  [[nodiscard]] std::optional<SimClockSample> latest() const;
  [[nodiscard]] std::uint64_t samples_received() const;

 private:
  class Listener;
  void on_sample(const SimClockSample& s);
  Participant& participant_;
  std::unique_ptr<Listener> listener_;
  dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::optional<SimClockSample> latest_;
  std::uint64_t received_ = 0;
};

/// A request to sim_world's clock.
struct SimControlCommand {
  enum class Kind { kPause, kResume, kSetFactor };
  Kind kind = Kind::kPause;
  /// kSetFactor: sim seconds per wall second (> 0); unset means as fast as possible.
  std::optional<double> real_time_factor;
};

/// The sender's end (centibots_sim_control, tests). Commands are reliable, volatile: send
/// only once wait_for_sim_world() saw sim_world's reader.
class SimControlSender {
 public:
  explicit SimControlSender(Participant& participant);
  ~SimControlSender();
  SimControlSender(const SimControlSender&) = delete;
  SimControlSender& operator=(const SimControlSender&) = delete;
  /// Polls (wall time) until a control reader has matched; false on timeout or stop.
  bool wait_for_sim_world(double timeout_s, const std::atomic<bool>& stop);
  /// Writes the command and waits up to `ack_timeout_s` for the readers to acknowledge it.
  bool send(const SimControlCommand& command, double ack_timeout_s = 2.0);

 private:
  Participant& participant_;
  dds::DataWriter* writer_ = nullptr;
  std::uint64_t sequence_number_ = 0;
};

/// sim_world's end: `on_command` runs on the DDS listener thread (queue it, do not step there).
class SimControlReceiver {
 public:
  using OnCommand = std::function<void(const SimControlCommand&)>;
  SimControlReceiver(Participant& participant, OnCommand on_command);
  ~SimControlReceiver();
  SimControlReceiver(const SimControlReceiver&) = delete;
  SimControlReceiver& operator=(const SimControlReceiver&) = delete;
  /// Samples that were not a valid command (unknown kind, bad factor).
  [[nodiscard]] std::uint64_t malformed() const { return malformed_.load(); }

 private:
  class Listener;
  Participant& participant_;
  OnCommand on_command_;
  std::unique_ptr<Listener> listener_;
  dds::DataReader* reader_ = nullptr;
  std::atomic<std::uint64_t> malformed_{0};
};

}  // namespace centibots
