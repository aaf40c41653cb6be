#include "centibots/common/clock.hpp"

#include <algorithm>
#include <cmath>

namespace centibots {

namespace {
// How long a sleeper waits between looks at the clock and its stop flag. Sim samples wake it
// sooner; this bounds the latency of stop() and of wall-clock deadlines.
constexpr auto kPoll = std::chrono::milliseconds(50);
// A floor on computed waits, so rounding near a deadline cannot spin the sleeper.
constexpr std::chrono::duration<double> kMinWait(0.0002);
}  // namespace

double WallClock::now_s() const {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool WallClock::sleep_until(double t_s, const std::atomic<bool>& stop) {
  std::unique_lock lock(mutex_);
  while (!stop.load()) {
    const double left = t_s - now_s();
    if (left <= 0) return true;
    cv_.wait_for(lock, std::min<std::chrono::duration<double>>(std::chrono::duration<double>(left), kPoll));
  }
  return false;
}

void WallClock::wake_all() { cv_.notify_all(); }

void SimClockFollower::on_sample(double sim_time_s, double real_time_factor, bool paused) {
  {
    std::lock_guard lock(mutex_);
    sample_sim_s_ = sim_time_s;
    sample_wall_ = Steady::now();
    rtf_ = std::isfinite(real_time_factor) && real_time_factor > 0 ? real_time_factor : 1.0;
    paused_ = paused;
  }
  cv_.notify_all();
}

double SimClockFollower::now_locked() const {
  if (!sample_sim_s_) return mode_ == Mode::kAuto ? wall_.now_s() : 0.0;
  double t = *sample_sim_s_;
  if (!paused_) {
    const double wall_dt = std::chrono::duration<double>(Steady::now() - sample_wall_).count();
    t += std::min(wall_dt, max_extrapolation_s_) * rtf_;
  }
  last_reported_s_ = std::max(last_reported_s_, t);
  return last_reported_s_;
}

double SimClockFollower::now_s() const {
  std::lock_guard lock(mutex_);
  return now_locked();
}

bool SimClockFollower::is_sim_time() const {
  std::lock_guard lock(mutex_);
  return sample_sim_s_.has_value();
}

bool SimClockFollower::has_sample() const { return is_sim_time(); }

bool SimClockFollower::paused() const {
  std::lock_guard lock(mutex_);
  return paused_;
}

bool SimClockFollower::sleep_until(double t_s, const std::atomic<bool>& stop) {
  std::unique_lock lock(mutex_);
  while (!stop.load()) {
    if ((sample_sim_s_ || mode_ == Mode::kAuto) && now_locked() >= t_s) return true;
    // Wake when extrapolated time should reach t_s, not at the next poll: a 10 ms timer must
    // not tick at the 50 ms poll (paused, or before the first sample, a sample wakes it).
    // Past the extrapolation cap time stands still until the next sample: poll.
    std::chrono::duration<double> wait = kPoll;
    const bool extrapolating =
        sample_sim_s_ && !paused_ &&
        std::chrono::duration<double>(Steady::now() - sample_wall_).count() < max_extrapolation_s_;
    if (extrapolating) {
      wait = std::min(wait, std::chrono::duration<double>((t_s - now_locked()) / rtf_));
    } else if (!sample_sim_s_ && mode_ == Mode::kAuto) {
      wait = std::min(wait, std::chrono::duration<double>(t_s - wall_.now_s()));
    }
    cv_.wait_for(lock, std::max(wait, kMinWait));
  }
  return false;
}

void SimClockFollower::wake_all() { cv_.notify_all(); }

bool PeriodicTimer::wait(const std::atomic<bool>& stop) {
  next_s_ += period_s_;
  const double now = clock_.now_s();
  if (next_s_ < now - period_s_) next_s_ = now;  // overloaded or time jumped: do not burst
  return clock_.sleep_until(next_s_, stop);
}

}  // namespace centibots
