#pragma once
// Internal to the annealer and its baselines: a fast generator for the inner loop and an
// Allocation that also lists its allocated vertices (O(1) random picks).
#include <cstdint>
#include <functional>
#include <vector>

#include "centibots/common/rng.hpp"
#include "centibots/spare/annealer.hpp"
#include "centibots/spare/costs.hpp"
#include "allocation_ops.hpp"

namespace centibots::spare::detail {

struct Fast {
  std::uint64_t s;
  std::uint64_t next() { return s = splitmix64(s); }
  // Lemire's multiply-shift: a uniform index without a division.
  int below(int n) { return static_cast<int>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32); }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

class Tracked {
 public:
  Tracked(const CostModel& m, std::vector<std::uint8_t> alloc) : a(m, std::move(alloc)), pos_(a.flags().size(), -1) {
    for (int v = 0; v < m.size(); ++v) {
      if (a.allocated(v)) add(v);
    }
  }
  double toggle(int v) {
    const double d = AllocationOps::toggle(a, v);
    if (a.allocated(v)) {
      add(v);
    } else {
      remove(v);
    }
    return d;
  }
  /// a.delta_toggle(v) and a.toggle(v) (the list left as it is), inline
  [[nodiscard]] double delta_toggle(int v) const { return AllocationOps::delta_toggle(a, v); }
  double toggle_unlisted(int v) { return AllocationOps::toggle(a, v); }
  /// Adds v to the robot list when it is not there, else removes it, leaving the allocation
  /// as it is: detail::cheapest_subset reads a vertex's toggles as deltas but keeps the list
  /// in the order the toggles would have left it (the random picks read it), so a seed gives
  /// the placement it gave when they were toggles. Between calls the list and the allocation
  /// may disagree; the caller makes them agree again.
  void relist(int v) {
    if (pos_[static_cast<std::size_t>(v)] < 0) {
      add(v);
    } else {
      remove(v);
    }
  }
  int random_allocated(Fast& f) const { return list_[static_cast<std::size_t>(f.below(static_cast<int>(list_.size())))]; }
  [[nodiscard]] bool any() const { return !list_.empty(); }
  [[nodiscard]] const std::vector<int>& allocated_list() const { return list_; }
  Allocation a;

 private:
  void add(int v) {
    pos_[static_cast<std::size_t>(v)] = static_cast<int>(list_.size());
    list_.push_back(v);
  }
  void remove(int v) {
    const int p = pos_[static_cast<std::size_t>(v)];
    const int last = list_.back();
    list_[static_cast<std::size_t>(p)] = last;
    pos_[static_cast<std::size_t>(last)] = p;
    list_.pop_back();
    pos_[static_cast<std::size_t>(v)] = -1;
  }
  std::vector<int> pos_;
  std::vector<int> list_;
};

/// Calls fn(y) for every vertex y whose toggle delta (Allocation::delta_toggle) can differ
/// after x was toggled in t: x itself and, as y's delta reads the robots near y, the nearest
/// robot of each of them and the seen counts of y and of what y sees, the vertices with x
/// near them, those with a robot near them that has x near it, those that see x or that x
/// sees, and those that see what x sees (y may come more than once). Not included: the c10
/// term, which changes for every vertex when the count crosses N_R*.
template <class Fn>
void for_each_affected(const CostModel& m, const Tracked& t, int x, Fn&& fn) {
  fn(x);
  for (const int y : m.near_rev(x)) {
    fn(y);
    if (!t.a.allocated(y)) continue;
    for (const int z : m.near_rev(y)) fn(z);
  }
  for (const int y : m.seen_from(x)) fn(y);
  for (const int u : m.sees(x)) {
    fn(u);
    for (const int y : m.seen_from(u)) fn(y);
  }
}

/// The count against N_R* (-1 below, 0 at, 1 above): the c10 term of every toggle delta
/// (|N_R* - N_R| one robot more or less) depends on nothing else.
inline int count_regime(const CostModel& m, const Tracked& t) {
  const int c = t.a.count();
  const int w = m.desired_robots();
  return (c > w) - (c < w);
}

/// N_R* distinct random vertices when respect_count, else each vertex with probability 1/2.
std::vector<std::uint8_t> random_allocation(const CostModel& m, Fast& f, bool respect_count);
/// Greedy from t's state: adds the vertex with the best delta while that lowers the cost.
long greedy_fill(const CostModel& m, Tracked& t);
/// Deterministic descent to a local minimum of single toggles and of relocations of a robot
/// to a vertex within c5's horizon (each pass takes every improving move it finds; a move
/// whose neighbourhood has not changed since it was last found not improving is skipped).
/// With changed_only: t was such a local minimum before those vertices were toggled, and only
/// the moves their toggles can have changed are looked at first.
long polish(const CostModel& m, Tracked& t, int max_passes, const std::vector<int>* changed_only = nullptr);
/// Exhaustive descent over small windows: for each robot, the cheapest allocation of the
/// robot's vertex and its window - 1 nearest neighbours (others fixed); never raises the cost.
/// With changed_only: only the windows of the robots at or near those vertices, at first.
long window_polish(const CostModel& m, Tracked& t, int window, int max_passes,
                   const std::vector<int>* changed_only = nullptr);
/// Exhaustive descent over windows centred on the vertices no robot sees: the vertex, up to
/// `robots` robots nearest it and its nearest free vertices, `window` in all, set to their
/// cheapest subset; until a pass changes nothing or max_passes; never raises the cost.
long coverage_windows(const CostModel& m, Tracked& t, int window, int robots, int max_passes);
/// Iterated local search: `kicks` random local relocations, each followed by a window descent
/// around it (the kicked robot's own window last) and undone when the cost rose, and more
/// until `min_moves` toggles were made; never raises the cost. `stop` (checked every 32
/// kicks) ends it early.
long kick_search(const CostModel& m, Tracked& t, Fast& f, int window, long kicks, long min_moves = 0,
                 const std::function<bool()>& stop = {});
/// Partition crossover: the vertices where t and `other` differ, grouped into places (joined
/// when near each other or one sees the other), and each place set to other's version when
/// that lowers t's cost. Never raises the cost.
long partition_crossover(const CostModel& m, Tracked& t, const std::vector<std::uint8_t>& other);
/// The result of an allocation, its cost fully recomputed.
AnnealResult finish(const CostModel& m, std::vector<std::uint8_t> alloc, long moves);

}  // namespace centibots::spare::detail
