#pragma once
// Time as every process sees it (DESIGN.md, "Time"): sim time from sim_world's clock when
// present, the wall clock otherwise, like ROS use_sim_time. Timers and sleeps are in that
// time, so a run can go faster than real time.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

namespace centibots {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Seconds: since the Unix epoch for the wall clock, since the run started for sim time.
  [[nodiscard]] virtual double now_s() const = 0;
  /// Blocks until now_s() >= t_s or `stop` becomes true; false when stopped.
  virtual bool sleep_until(double t_s, const std::atomic<bool>& stop) = 0;
  bool sleep_for(double dt_s, const std::atomic<bool>& stop) { return sleep_until(now_s() + dt_s, stop); }
  [[nodiscard]] virtual bool is_sim_time() const = 0;
  /// Wakes every sleeper so it can look at its stop flag again.
  virtual void wake_all() = 0;
};

class WallClock final : public Clock {
 public:
  [[nodiscard]] double now_s() const override;
  bool sleep_until(double t_s, const std::atomic<bool>& stop) override;
  [[nodiscard]] bool is_sim_time() const override { return false; }
  void wake_all() override;

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
};

/// Follows a published sim clock. Between samples it extrapolates with the last measured
/// real-time factor, for at most `max_extrapolation_s` wall seconds after a sample, and never
/// goes backward; while the clock is paused it does not extrapolate at all. Before the first
/// sample it reports the wall clock (mode kAuto) or blocks sleepers (mode kSimOnly).
class SimClockFollower final : public Clock {
 public:
  enum class Mode { kAuto, kSimOnly };
  explicit SimClockFollower(Mode mode, double max_extrapolation_s = 0.5)
      : mode_(mode), max_extrapolation_s_(max_extrapolation_s) {}

  /// Feeds one clock sample (from the clock topic's listener thread).
  void on_sample(double sim_time_s, double real_time_factor, bool paused);

  [[nodiscard]] double now_s() const override;
  bool sleep_until(double t_s, const std::atomic<bool>& stop) override;
  [[nodiscard]] bool is_sim_time() const override;
  void wake_all() override;
  [[nodiscard]] bool has_sample() const;
  /// The last sample said sim_world is paused: now_s() stands still until a running sample.
  [[nodiscard]] bool paused() const;

 private:
  double now_locked() const;
  using Steady = std::chrono::steady_clock;
  const Mode mode_;
  const double max_extrapolation_s_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<double> sample_sim_s_;
  Steady::time_point sample_wall_;
  double rtf_ = 1.0;
  bool paused_ = false;
  mutable double last_reported_s_ = 0.0;
  WallClock wall_;
};

/// Fires at a fixed period in a Clock's time without drifting: next = previous + period.
class PeriodicTimer {
 public:
  PeriodicTimer(Clock& clock, double period_s) : clock_(clock), period_s_(period_s), next_s_(clock.now_s()) {}
  /// Sleeps until the next tick; false when stopped. Skips ticks missed while overloaded.
  bool wait(const std::atomic<bool>& stop);

 private:
  Clock& clock_;
  double period_s_;
  double next_s_;
};

}  // namespace centibots
