#pragma once
// Internal to the annealer: the single-move descent and the window descent, each resumed
// where it last converged.
#include <cstdint>
#include <optional>
#include <vector>

#include "tracked.hpp"

namespace centibots::spare::detail {

/// A run calls the descents a dozen times (after the annealing, the windows, the kicks, the
/// crossover, the coverage windows), each from an allocation that differs from where that
/// descent last converged in a few places. A full pass looks at every vertex and every
/// robot's window again (~0.2 and ~0.5 ms on willow_garage); resumed, a call looks first at
/// the moves the toggles since can have changed (polish's and window_polish's changed_only)
/// and ends at a local minimum of the same moves. A full pass when the count crossed N_R*
/// (every toggle's c10 term changed) or on the first call.
class Descents {
 public:
  /// resume false: every call a full pass (a single run keeps its placements bit for bit:
  /// resumed, the descents can take other moves in another order, and the shipped office's
  /// search placement for seed 1 came out 2 higher)
  Descents(const CostModel& m, int window, int window_passes, bool resume = true)
      : m_(m), window_(window), passes_(window_passes), resume_(resume) {}
  long polish(Tracked& t) {
    return resume(t, polished_, [&](const std::vector<int>* c) { return detail::polish(m_, t, 50, c); });
  }
  long windows(Tracked& t) {
    return resume(t, windowed_, [&](const std::vector<int>* c) { return detail::window_polish(m_, t, window_, passes_, c); });
  }
  /// Both descents count as converged at t's allocation (one that a run's descents and kicks
  /// ended on), so the next calls look only at what changed since.
  void converged_at(const Tracked& t) {
    polished_ = windowed_ = Mark{t.a.flags(), count_regime(m_, t)};
  }

 private:
  struct Mark {
    std::vector<std::uint8_t> flags;
    int regime = 0;
  };
  template <class Run>
  long resume(Tracked& t, std::optional<Mark>& mark, Run&& run) {
    long moves = 0;
    if (resume_ && mark && mark->regime == count_regime(m_, t)) {
      changed_.clear();
      const auto& now = t.a.flags();
      for (std::size_t v = 0; v < now.size(); ++v) {
        if (now[v] != mark->flags[v]) changed_.push_back(static_cast<int>(v));
      }
      if (!changed_.empty()) moves = run(&changed_);
    } else {
      moves = run(nullptr);
    }
    mark = Mark{t.a.flags(), count_regime(m_, t)};
    return moves;
  }
  const CostModel& m_;
  int window_;
  int passes_;
  bool resume_;
  std::optional<Mark> polished_;
  std::optional<Mark> windowed_;
  std::vector<int> changed_;
};

}  // namespace centibots::spare::detail
