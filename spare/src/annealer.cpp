#include "centibots/spare/annealer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>

#include "descents.hpp"
#include "parallel.hpp"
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
  r.get("greedy_parent", o.greedy_parent);
  r.get("parent_kick_share", o.parent_kick_share);
  r.get("child_rounds", o.child_rounds);
  r.get("child_copies", o.child_copies);
  r.get("child_kick_share", o.child_kick_share);
  r.get("threads", o.threads);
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
  if (o.parent_kick_share && !(*o.parent_kick_share >= 0)) e.add(key("parent_kick_share"), "must be >= 0");
  if (o.child_rounds < 0) e.add(key("child_rounds"), "must be >= 0, got " + std::to_string(o.child_rounds));
  if (o.child_copies < 1) e.add(key("child_copies"), "must be >= 1, got " + std::to_string(o.child_copies));
  if (!(o.child_kick_share >= 0)) e.add(key("child_kick_share"), "must be >= 0");
  if (o.threads < 1) e.add(key("threads"), "must be >= 1, got " + std::to_string(o.threads));
  if (o.min_kick_moves < 0) e.add(key("min_kick_moves"), "must be >= 0, got " + std::to_string(o.min_kick_moves));
  if (o.window_passes < 0) e.add(key("window_passes"), "must be >= 0, got " + std::to_string(o.window_passes));
  if (o.relocate_local_fraction < 0 || o.relocate_local_fraction > 1) {
    e.add(key("relocate_local_fraction"), "must be in [0, 1]");
  }
}

namespace {

using detail::Descents;
using detail::Fast;
using detail::Stop;
using detail::StopCheck;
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
long coverage_descent(const CostModel& m, const AnnealOptions& o, Tracked& t, Descents& descents) {
  if (o.coverage_window_size <= 1) return 0;
  long moves = 0;
  for (int round = 0; round < std::max(1, o.window_passes); ++round) {
    const double before = t.a.cost();
    moves += detail::coverage_windows(m, t, o.coverage_window_size, o.coverage_window_robots, o.window_passes);
    if (t.a.cost() >= before - 1e-9) break;
    moves += descents.polish(t);
    moves += descents.windows(t);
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

// An annealing in progress: the allocation, its stream, the best allocation seen.
struct Chain {
  Tracked t;
  Fast f;
  std::vector<std::uint8_t> best;
  double best_cost = 0.0;
};

// The paper's linear cooling (3.2): T_k = T0 (1 - k / steps), per_level picks at each level.
struct Schedule {
  double t0 = 1.0;
  int steps = 1;
  long per_level = 1;
};

// What a run or a stage reached (cancelled: nothing usable).
struct Run {
  std::vector<std::uint8_t> best;
  double cost = 0.0;
  bool deadline = false;
  bool cancelled = false;
  long moves = 0;
};

// The kick search (detail::kick_search) on t with `share` of the kicks (kicks_per_robot x
// N_R, and more up to min_kick_moves toggles), then the descent; how it stopped.
Stop kicks(const CostModel& m, const AnnealOptions& o, double share, Tracked& t, Fast& f, const StopCheck& stop,
           Descents& descents, long& moves) {
  Stop why = Stop::kNo;
  const auto over = [&] {
    why = stop.now();
    return why != Stop::kNo;
  };
  moves += detail::kick_search(m, t, f, o.window_size, std::lround(o.kicks_per_robot * share * t.a.count()),
                               std::lround(static_cast<double>(o.min_kick_moves) * share), over);
  if (why == Stop::kNo) why = stop.now();
  if (why == Stop::kNo) moves += descents.polish(t);
  return why;
}

// One annealing run from c (see annealer.hpp): the cooling, the best allocation seen
// polished, the greedy guard (`greedy`, when given), the windows and `kick_share` of the
// local search. With finish_windows (a run alone) the last window pass and the coverage
// windows too; parents leave them to the child.
Run one_run(const CostModel& m, const AnnealOptions& o, const Mover& mover, const Schedule& s, Chain c,
            const StopCheck& stop, const Tracked* greedy, double kick_share, bool finish_windows) {
  Run run;
  long& moves = run.moves;
  bool deadline = false;
  for (int step = 0; step < s.steps; ++step) {
    const double inv_t = 1.0 / (s.t0 - step * (s.t0 / s.steps));
    for (long k = 0; k < s.per_level; ++k, ++moves) mover.step(c.t, c.f, inv_t);
    if (c.t.a.cost() < c.best_cost - 1e-9) {
      c.best_cost = c.t.a.cost();
      c.best = c.t.a.flags();
    }
    const Stop why = stop.now();
    if (why == Stop::kCancelled) {
      run.cancelled = true;
      return run;
    }
    if (why == Stop::kDeadline) {
      deadline = true;
      break;
    }
  }
  std::vector<std::uint8_t>& best = c.best;
  double& best_cost = c.best_cost;
  Tracked& t = c.t;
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
  if (greedy != nullptr && !deadline) {
    // Never worse than the greedy baseline: its allocation, polished, competes here.
    if (greedy->a.cost() < best_cost - 1e-9) {
      best_cost = greedy->a.cost();
      best = greedy->a.flags();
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
    Descents descents(m, o.window_size, o.window_passes, !finish_windows);
    moves += descents.windows(w);
    moves += descents.polish(w);
    if (o.kicks_per_robot > 0 && kick_share > 0) {
      const Stop why = kicks(m, o, kick_share, w, c.f, stop, descents, moves);
      if (why == Stop::kCancelled) {
        run.cancelled = true;
        return run;
      }
      deadline = why == Stop::kDeadline;
    }
    if (!deadline && finish_windows) moves += descents.windows(w);
    if (!deadline && finish_windows) moves += coverage_descent(m, o, w, descents);
    if (w.a.cost() < best_cost - 1e-9) {
      best_cost = w.a.cost();
      best = w.a.flags();
    }
  }
  run.best = std::move(best);
  run.cost = best_cost;
  run.deadline = deadline;
  return run;
}

// Combines runs into `child`: the cheapest, then each other run's places where it is cheaper
// there (detail::partition_crossover, never raising the cost); the moves it took.
long combine(const CostModel& m, std::vector<Run>& runs, std::optional<Tracked>& child) {
  long moves = 0;
  std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.cost < b.cost; });
  for (Run& run : runs) {
    if (!child) {
      child.emplace(m, std::move(run.best));
    } else {
      moves += detail::partition_crossover(m, *child, run.best);
    }
  }
  return moves;
}

}  // namespace

Expected<AnnealResult, SpareError> anneal(const CostModel& m, const AnnealOptions& o, std::uint64_t seed,
                                          const StopWhen& stop) {
  const int n = m.size();
  if (n == 0) return unexpected(SpareError{SpareError::Kind::kNoGraph, "the TG has no vertex"});
  const auto cancelled_error = [] { return unexpected(SpareError{SpareError::Kind::kCancelled, "annealing cancelled"}); };
  detail::CriticalPath path;
  std::atomic<bool> cancelled{false};
  const StopCheck on_caller{&stop, nullptr};
  const StopCheck on_worker{&stop, &cancelled};
  const auto check = [&](bool caller) -> const StopCheck& { return caller ? on_caller : on_worker; };
  const bool count_matters = m.weights()[9] != 0.0;
  const int parents = std::max(1, o.crossover_parents);
  long moves = 0;
  // The start (the paper's random allocation of N_R* robots, or the greedy one) and T0, on
  // stream 0: crossover_parents 1 gives the single run's placement.
  Chain start{Tracked(m, std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0)),
              Fast{derive_seed(seed, "spare.anneal", 0)}, {}, 0.0};
  if (o.greedy_start) {
    moves += detail::greedy_fill(m, start.t);
  } else {
    start.t = Tracked(m, detail::random_allocation(m, start.f, count_matters));
  }
  const Mover mover{m, o, count_matters && o.relocate_probability > 0};
  Schedule sched;
  sched.t0 = o.initial_temperature ? *o.initial_temperature : initial_temperature(start.t, start.f, n, o.initial_acceptance);
  sched.steps = o.cooling_steps;
  // At least picks_per_vertex x n picks per level, more on small graphs so every instance
  // gets min_moves picks.
  sched.per_level = std::max<long>(std::lround(n * o.picks_per_vertex), (o.min_moves + o.cooling_steps - 1) / o.cooling_steps);
  start.best = start.t.a.flags();
  start.best_cost = start.t.a.cost();
  // The greedy allocation, polished (greedy_guard; it does not depend on the seed): a job
  // beside the parents. A single run lets it compete before its windows, as it always did;
  // with parents it is one more input to the crossover, so the child is never above it.
  const bool guard = o.greedy_guard && !o.greedy_start;
  // greedy_parent (annealer.hpp): the last parent anneals from the greedy allocation, and its
  // job makes the guard from the same fill, in place of the job beside the parents.
  const bool greedy_parent = parents > 1 && o.greedy_parent && !o.greedy_start;
  std::optional<Tracked> greedy;
  long greedy_moves = 0;
  const auto greedy_filled = [&] {
    Tracked t(m, std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0));
    greedy_moves += detail::greedy_fill(m, t);
    return t;
  };
  const auto make_greedy = [&](Tracked filled) {
    greedy.emplace(std::move(filled));
    if (o.polish) greedy_moves += detail::polish(m, *greedy, 50);
  };
  if (guard && parents == 1) make_greedy(greedy_filled());
  // The parents, each from the start on its own stream (stream p), with parent_kick_share of
  // the kicks; jobs 0..parents-1, then the greedy one. Only the start is shared: sharing the
  // first half of the cooling as well (to pay its picks once) raised willow_garage's median
  // search cost over 11 seeds from 1880 to 1914 with 4 parents; the parents' differences
  // that the crossover lives on form early.
  const double parent_share = parents == 1 ? 1.0 : (o.parent_kick_share ? *o.parent_kick_share : 1.0 / parents);
  std::vector<Run> runs(static_cast<std::size_t>(parents));
  const int guard_jobs = guard && parents > 1 && !greedy_parent ? 1 : 0;
  detail::run_jobs(parents + guard_jobs, o.threads, stop, cancelled, path, [&](int job, bool caller) {
    if (job == parents) {
      make_greedy(greedy_filled());
      return;
    }
    Chain c = start;
    if (job > 0) c.f = Fast{derive_seed(seed, "spare.anneal", static_cast<std::uint64_t>(job))};
    Schedule own = sched;
    if (greedy_parent && job == parents - 1) {
      c.t = greedy_filled();
      if (guard) make_greedy(c.t);
      c.best = c.t.a.flags();
      c.best_cost = c.t.a.cost();
      // T0 by the same rule, from this start's uphill moves
      if (!o.initial_temperature) own.t0 = initial_temperature(c.t, c.f, n, o.initial_acceptance);
    }
    runs[static_cast<std::size_t>(job)] = one_run(m, o, mover, own, std::move(c), check(caller),
                                                  parents == 1 && guard ? &*greedy : nullptr, parent_share, parents == 1);
  });
  moves += greedy_moves;
  bool deadline = false;
  for (const Run& run : runs) {
    if (run.cancelled) return cancelled_error();
    moves += run.moves;
    deadline = deadline || run.deadline;
  }
  if (cancelled.load()) return cancelled_error();
  if (parents > 1 && greedy && !deadline) {
    Run g;
    g.best = greedy->a.flags();
    g.cost = greedy->a.cost();
    runs.push_back(std::move(g));
  }
  std::optional<Tracked> child;
  Descents descents(m, o.window_size, o.window_passes);
  const bool descend = parents > 1 && !deadline && o.polish && o.window_size > 1;
  moves += combine(m, runs, child);
  if (descend) {
    // The child (annealer.hpp): the descents, child_rounds rounds of the local search on
    // child_copies copies, each on its own stream with child_kick_share of the kicks, crossed
    // back into the child, then the windows and the coverage windows once.
    moves += descents.polish(*child);
    moves += descents.windows(*child);
    moves += descents.polish(*child);
    const int copies = std::max(1, o.child_copies);
    for (int round = 0; round < o.child_rounds && o.kicks_per_robot > 0 && o.child_kick_share > 0 && !deadline; ++round) {
      std::vector<Run> kicked(static_cast<std::size_t>(copies));
      detail::run_jobs(copies, o.threads, stop, cancelled, path, [&](int k, bool caller) {
        Tracked copy = *child;
        Descents mine(m, o.window_size, o.window_passes);
        mine.converged_at(copy);  // the child's descents converged there
        Fast f{derive_seed(seed, "spare.anneal.child", static_cast<std::uint64_t>(round * copies + k))};
        Run& out = kicked[static_cast<std::size_t>(k)];
        const Stop why = kicks(m, o, o.child_kick_share, copy, f, check(caller), mine, out.moves);
        out.cancelled = why == Stop::kCancelled;
        out.deadline = why == Stop::kDeadline;
        out.cost = copy.a.cost();
        out.best = copy.a.flags();
      });
      for (const Run& k : kicked) {
        if (k.cancelled) return cancelled_error();
        moves += k.moves;
        deadline = deadline || k.deadline;
      }
      if (cancelled.load()) return cancelled_error();
      // The child itself competes too (a copy's kicks never raise its cost, so it only
      // matters after a deadline).
      Run self;
      self.best = child->a.flags();
      self.cost = child->a.cost();
      kicked.push_back(std::move(self));
      child.reset();
      moves += combine(m, kicked, child);
      if (!deadline) moves += descents.polish(*child);
    }
    if (!deadline) moves += descents.windows(*child);
    if (!deadline) moves += coverage_descent(m, o, *child, descents);
  }
  AnnealResult r = detail::finish(m, child->a.flags(), moves);
  r.deadline_reached = deadline;
  r.critical_cpu_ms = path.total();
  return r;
}

}  // namespace centibots::spare
