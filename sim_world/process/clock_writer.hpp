#pragma once
// sim_world's clock samples leave the simulation thread, as body states do (state_publisher.hpp):
// a DDS write waits for the participant's send lock, which the state and radio writer
// threads and the reliable writers' heartbeats also take, and with 200 robot processes on
// 2 cores the holder is often off the CPU. The loop spent 0.2 to 1.9 s of a wall second in
// the "clock" phase of its stats lines, writing two samples. Only the newest sample matters
// (the topic keeps one), so a sample not yet written is replaced by the next.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "centibots/services/dds_clock.hpp"

namespace centibots {

class ClockWriter {
 public:
  explicit ClockWriter(Participant& participant) : clock_(participant), thread_([this] { run(); }) {}
  ~ClockWriter() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  ClockWriter(const ClockWriter&) = delete;
  ClockWriter& operator=(const ClockWriter&) = delete;

  void post(const SimClockSample& sample) {
    {
      std::lock_guard lock(mutex_);
      pending_ = sample;
    }
    cv_.notify_one();
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (true) {
      cv_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      const SimClockSample s = *pending_;
      pending_.reset();
      lock.unlock();
      clock_.publish(s.sim_time_s, s.real_time_factor, s.target_factor, s.paused, s.tick);
      lock.lock();
    }
  }

  SimClockPublisher clock_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<SimClockSample> pending_;
  bool stop_ = false;
  std::thread thread_;  // last: started once the rest exists
};

}  // namespace centibots
