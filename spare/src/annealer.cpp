#include "centibots/spare/annealer.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "tracked.hpp"

namespace centibots::spare {

void read_config(ConfigReader& r, AnnealOptions& o) {
  r.get("cooling_steps", o.cooling_steps);
  r.get("min_moves", o.min_moves);
  r.get("initial_temperature", o.initial_temperature);
  r.get("initial_acceptance", o.initial_acceptance);
  r.get("relocate_probability", o.relocate_probability);
  r.get("relocate_local_fraction", o.relocate_local_fraction);
  r.get("greedy_start", o.greedy_start);
  r.get("greedy_guard", o.greedy_guard);
  r.get("polish", o.polish);
  r.get("window_size", o.window_size);
  r.get("window_passes", o.window_passes);
  r.get("picks_per_vertex", o.picks_per_vertex);
  r.get("kicks_per_robot", o.kicks_per_robot);
  r.get("min_kick_moves", o.min_kick_moves);
  r.get("coverage_window_size", o.coverage_window_size);
  r.get("coverage_window_robots", o.coverage_window_robots);
  r.get("crossover_parents", o.crossover_parents);
}

void validate(const AnnealOptions& o, const std::string& path, ConfigErrors& e) {
  const auto key = [&](const char* k) { return path.empty() ? std::string(k) : path + "." + k; };
  if (o.cooling_steps < 1) e.add(key("cooling_steps"), "must be >= 1, got " + std::to_string(o.cooling_steps));
  if (o.min_moves < 0) e.add(key("min_moves"), "must be >= 0, got " + std::to_string(o.min_moves));
  if (o.initial_temperature && !(*o.initial_temperature > 0)) e.add(key("initial_temperature"), "must be > 0");
  if (!(o.initial_acceptance > 0 && o.initial_acceptance < 1)) e.add(key("initial_acceptance"), "must be in (0, 1)");
  if (o.relocate_probability < 0 || o.relocate_probability > 1) e.add(key("relocate_probability"), "must be in [0, 1]");
  if (o.window_size < 0 || o.window_size > 16) e.add(key("window_size"), "must be in [0, 16], got " + std::to_string(o.window_size));
  if (!(o.picks_per_vertex > 0)) e.add(key("picks_per_vertex"), "must be > 0");
  if (!(o.kicks_per_robot >= 0)) e.add(key("kicks_per_robot"), "must be >= 0");
  if (o.coverage_window_size < 0 || o.coverage_window_size > 16) {
    e.add(key("coverage_window_size"), "must be in [0, 16], got " + std::to_string(o.coverage_window_size));
  }
  if (o.coverage_window_robots < 0) {
    e.add(key("coverage_window_robots"), "must be >= 0, got " + std::to_string(o.coverage_window_robots));
  }
  if (o.crossover_parents < 1) {
    e.add(key("crossover_parents"), "must be >= 1, got " + std::to_string(o.crossover_parents));
  }
  if (o.min_kick_moves < 0) e.add(key("min_kick_moves"), "must be >= 0, got " + std::to_string(o.min_kick_moves));
  if (o.window_passes < 0) e.add(key("window_passes"), "must be >= 0, got " + std::to_string(o.window_passes));
  if (o.relocate_local_fraction < 0 || o.relocate_local_fraction > 1) {
    e.add(key("relocate_local_fraction"), "must be in [0, 1]");
  }
}

namespace {

using detail::Fast;
using detail::Tracked;

// One SA pick (paper, 3.2: a random vertex, its local delta, exp(-dC/T)); with relocations,
// a random robot moves to a random vertex near it (or anywhere) instead. A relocation is
// applied as "u out" and then v evaluated: measured faster here than evaluating both
// without applying (Allocation::delta_relocate), since toggling back in is cheap.
struct Mover {
  const CostModel& m;
  const AnnealOptions& o;
  bool relocations;

  // One pick at temperature 1 / inv_t; false when it was a no-op.
  bool step(Tracked& t, Fast& f, double inv_t) const {
    if (relocations && t.any() && f.unit() < o.relocate_probability) {
      const int u = t.random_allocated(f);
      const auto& near = m.near(u);
      const bool local = !near.empty() && f.unit() < o.relocate_local_fraction;
      const int v = local ? near[static_cast<std::size_t>(f.below(static_cast<int>(near.size())))].v : f.below(m.size());
      if (t.a.allocated(v)) return false;
      const double d = t.toggle(u) + t.delta_toggle(v);
      t.toggle(d < 0 || f.unit() < std::exp(-d * inv_t) ? v : u);
      return true;
    }
    const int v = f.below(m.size());
    const double d = t.delta_toggle(v);
    if (d < 0 || f.unit() < std::exp(-d * inv_t)) t.toggle(v);
    return true;
  }
};

// The windows centred on unseen vertices (detail::coverage_windows) and, while they lower the
// cost, the single-move descent, the robots' windows and they again: with window_passes
// large enough the result is a local minimum of both kinds of windows. 0 moves when off.
long coverage_descent(const CostModel& m, const AnnealOptions& o, Tracked& t) {
  if (o.coverage_window_size <= 1) return 0;
  long moves = 0;
  for (int round = 0; round < std::max(1, o.window_passes); ++round) {
    const double before = t.a.cost();
    moves += detail::coverage_windows(m, t, o.coverage_window_size, o.coverage_window_robots, o.window_passes);
    if (t.a.cost() >= before - 1e-9) break;
    moves += detail::polish(m, t, 50);
    moves += detail::window_polish(m, t, o.window_size, o.window_passes);
  }
  return moves;
}

// T0 so that the average uphill single toggle of the start is accepted with probability p0.
double initial_temperature(const Tracked& t, Fast& f, int n, double p0) {
  double sum = 0.0;
  int ups = 0;
  for (int i = 0; i < 200; ++i) {
    const double d = t.delta_toggle(f.below(n));
    if (d > 1e-9) {
      sum += d;
      ++ups;
    }
  }
  return ups > 0 ? (sum / ups) / -std::log(p0) : 1.0;
}

// What one annealing run reached (cancelled: nothing usable).
struct Run {
  std::vector<std::uint8_t> best;
  double cost = 0.0;
  bool deadline = false;
  bool cancelled = false;
};

// One annealing run and its local search (see annealer.hpp), from f's stream. `greedy`
// gives the polished greedy allocation (computed on the first call: it does not depend on
// the seed, so several runs share it). Without finish_windows the last window pass and the
// coverage windows are left out (the crossover's caller runs them once, on the child).
Run one_run(const CostModel& m, const AnnealOptions& o, Fast& f, const StopWhen& stop,
            const std::function<const Tracked*()>& greedy, long& moves, bool finish_windows) {
  const int n = m.size();
  const bool count_matters = m.weights()[9] != 0.0;
  Run run;
  Tracked t(m, o.greedy_start ? std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0)
                              : detail::random_allocation(m, f, count_matters));
  if (o.greedy_start) moves += detail::greedy_fill(m, t);
  const Mover mover{m, o, count_matters && o.relocate_probability > 0};
  const double t0 = o.initial_temperature ? *o.initial_temperature : initial_temperature(t, f, n, o.initial_acceptance);
  // Linear cooling (paper, 3.2): T_k = T0 (1 - k / steps); at least n picks per level, more
  // on small graphs so every instance gets min_moves picks.
  const double dt = t0 / o.cooling_steps;
  const long per_level = std::max<long>(std::lround(n * o.picks_per_vertex),
                                        (o.min_moves + o.cooling_steps - 1) / o.cooling_steps);
  std::vector<std::uint8_t>& best = run.best;
  best = t.a.flags();
  double best_cost = t.a.cost();
  bool deadline = false;
  for (int step = 0; step < o.cooling_steps; ++step) {
    const double inv_t = 1.0 / (t0 - step * dt);
    for (long k = 0; k < per_level; ++k, ++moves) mover.step(t, f, inv_t);
    if (t.a.cost() < best_cost - 1e-9) {
      best_cost = t.a.cost();
      best = t.a.flags();
    }
    if (stop.cancel && stop.cancel()) {
      run.cancelled = true;
      return run;
    }
    if (stop.deadline && std::chrono::steady_clock::now() >= *stop.deadline) {
      deadline = true;
      break;
    }
  }
  if (o.polish && !deadline) {
    // The descent starts from the best allocation seen, so it never ends above it (and with
    // a greedy start, never above the greedy baseline).
    if (t.a.cost() > best_cost + 1e-9) t = Tracked(m, best);
    moves += detail::polish(m, t, 50);
    if (t.a.cost() < best_cost) {
      best_cost = t.a.cost();
      best = t.a.flags();
    }
  }
  if (o.greedy_guard && !deadline && !o.greedy_start) {
    // Never worse than the greedy baseline: its allocation, polished, competes at the end.
    const Tracked* g = greedy();
    if (g->a.cost() < best_cost - 1e-9) {
      best_cost = g->a.cost();
      best = g->a.flags();
    }
  }
  if (o.polish && o.window_size > 1 && !deadline) {
    // The winner's windows (see detail::window_polish) and the single-move descent again
    // (relocations beyond the window), the local search from there, and the windows last, then
    // the coverage windows, so the result is a local minimum of every window when
    // window_passes let them converge. The coverage windows run once, at the end: before the
    // kicks as well, they cost willow_garage twice the time (+1.7 ms, not +1.1) for a median
    // gap of 0.086 instead of 0.098 over 21 seeds.
    Tracked w(m, best);
    moves += detail::window_polish(m, w, o.window_size, o.window_passes);
    moves += detail::polish(m, w, 50);
    // kicks_per_robot x N_R kicks, and more up to min_kick_moves toggles (see annealer.hpp).
    const long kicks = std::lround(o.kicks_per_robot * w.a.count());
    if (o.kicks_per_robot > 0) {
      const auto over = [&] {
        return (stop.cancel && stop.cancel()) || (stop.deadline && std::chrono::steady_clock::now() >= *stop.deadline);
      };
      moves += detail::kick_search(m, w, f, o.window_size, kicks, o.min_kick_moves, over);
      if (stop.cancel && stop.cancel()) {
        run.cancelled = true;
        return run;
      }
      deadline = stop.deadline && std::chrono::steady_clock::now() >= *stop.deadline;
      if (!deadline) moves += detail::polish(m, w, 50);
    }
    if (!deadline && finish_windows) moves += detail::window_polish(m, w, o.window_size, o.window_passes);
    if (!deadline && finish_windows) moves += coverage_descent(m, o, w);
    if (w.a.cost() < best_cost - 1e-9) {
      best_cost = w.a.cost();
      best = w.a.flags();
    }
  }
  run.cost = best_cost;
  run.deadline = deadline;
  return run;
}

}  // namespace

Expected<AnnealResult, SpareError> anneal(const CostModel& m, const AnnealOptions& o, std::uint64_t seed,
                                          const StopWhen& stop) {
  const int n = m.size();
  if (n == 0) return unexpected(SpareError{SpareError::Kind::kNoGraph, "the TG has no vertex"});
  long moves = 0;
  std::optional<Tracked> greedy;
  const auto greedy_of = [&]() -> const Tracked* {
    if (!greedy) {
      greedy.emplace(m, std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0));
      moves += detail::greedy_fill(m, *greedy);
      if (o.polish) moves += detail::polish(m, *greedy, 50);
    }
    return &*greedy;
  };
  // crossover_parents runs, each on its own stream (run 0's is that of a single run, so 1
  // gives the single run's placement), combined into `child` one by one.
  const int parents = std::max(1, o.crossover_parents);
  AnnealOptions share = o;
  share.kicks_per_robot = o.kicks_per_robot / parents;
  share.min_kick_moves = o.min_kick_moves / parents;
  std::optional<Tracked> child;
  bool deadline = false;
  for (int p = 0; p < parents && !deadline; ++p) {
    Fast f{derive_seed(seed, "spare.anneal", static_cast<std::uint64_t>(p))};
    Run run = one_run(m, parents == 1 ? o : share, f, stop, greedy_of, moves, parents == 1);
    if (run.cancelled) return unexpected(SpareError{SpareError::Kind::kCancelled, "annealing cancelled"});
    deadline = run.deadline;
    if (!child) {
      child.emplace(m, std::move(run.best));
    } else {
      // From the cheaper parent, the other's places where they are cheaper.
      if (run.cost < child->a.cost() - 1e-9) {
        std::vector<std::uint8_t> other = child->a.flags();
        child.emplace(m, std::move(run.best));
        run.best = std::move(other);
      }
      moves += detail::partition_crossover(m, *child, run.best);
    }
  }
  if (parents > 1 && !deadline && o.polish && o.window_size > 1) {
    moves += detail::polish(m, *child, 50);
    moves += detail::window_polish(m, *child, o.window_size, o.window_passes);
    moves += detail::polish(m, *child, 50);
    moves += coverage_descent(m, o, *child);
  }
  AnnealResult r = detail::finish(m, child->a.flags(), moves);
  r.deadline_reached = deadline;
  return r;
}

}  // namespace centibots::spare
