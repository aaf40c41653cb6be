#pragma once
// The sim clock on DDS: sim_world publishes it; every other process follows it.
#include <memory>

#include "centibots/common/clock.hpp"
#include "centibots/services/participant.hpp"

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

}  // namespace centibots
