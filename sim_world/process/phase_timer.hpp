#pragma once
// Where sim_world's loop spends its wall time, phase by phase, between two stats lines: the
// profile of a run at 200 processes without a profiler (and cheap: one clock read a phase).
#include <array>
#include <chrono>
#include <cstddef>
#include <string>

#include <spdlog/fmt/fmt.h>

namespace centibots {

class PhaseTimer {
 public:
  enum Phase : std::size_t { kInputs, kStep, kRadio, kBodies, kTruth, kClock, kPacing, kCount };

  /// Charges the time since the previous lap to `phase`.
  void lap(Phase phase) {
    const auto now = std::chrono::steady_clock::now();
    wall_s_[phase] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  void count_tick() { ++ticks_; }
  void count_state() { ++states_; }
  void count_laser() { ++lasers_; }
  void count_camera() { ++cameras_; }

  /// One line for the log, then starts over.
  std::string report_and_reset() {
    static constexpr std::array<const char*, kCount> kNames{"inputs", "step",  "radio", "bodies",
                                                             "truth",  "clock", "pacing"};
    double total = 0.0;
    for (double s : wall_s_) total += s;
    std::string out = fmt::format("loop {} ticks in {:.2f} wall s:", ticks_, total);
    for (std::size_t i = 0; i < kCount; ++i) out += fmt::format(" {} {:.2f}", kNames[i], wall_s_[i]);
    out += fmt::format("; writes: states {} lasers {} cameras {}", states_, lasers_, cameras_);
    wall_s_.fill(0.0);
    ticks_ = states_ = lasers_ = cameras_ = 0;
    return out;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::array<double, kCount> wall_s_{};
  std::uint64_t ticks_ = 0, states_ = 0, lasers_ = 0, cameras_ = 0;
};

}  // namespace centibots
