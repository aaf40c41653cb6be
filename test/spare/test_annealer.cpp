// Annealing: below random, no worse than greedy, reproducible, stoppable.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>
#include <utility>

#include "centibots/common/rng.hpp"
#include "centibots/spare/planner.hpp"
#include "office_planner_suite.hpp"
#include "test_helpers.hpp"

namespace centibots::spare {
namespace {

class Annealer : public test::OfficePlannerSuite {};

TEST_F(Annealer, BelowRandomAndNoWorseThanGreedy) {
  for (const char* mission : {"search", "protect"}) {
    for (std::uint64_t seed : {1U, 2U, 3U}) {
      PlaceRequest r = request(mission);
      r.seed = seed;
      auto p = planner_->place(r);
      ASSERT_TRUE(p) << p.error().message;
      EXPECT_LT(p->cost, p->random_cost) << mission << " seed " << seed;
      EXPECT_LE(p->cost, p->greedy_cost) << mission << " seed " << seed;
    }
  }
}

// The guarantee comes from the polished greedy allocation competing at the end, so it holds
// for any seed, robot count and schedule, also a very short one.
TEST_F(Annealer, NeverWorseThanGreedyAcrossInstances) {
  for (const char* mission : {"search", "protect"}) {
    for (const int robots : {3, 12, 45}) {
      PlaceRequest r = request(mission);
      r.robots = robots;
      auto model = planner_->model_for(r);
      ASSERT_TRUE(model) << model.error().message;
      const double greedy = greedy_baseline(**model).cost;
      for (const int steps : {2, 60}) {
        AnnealOptions o = planner_->config().annealing;
        o.cooling_steps = steps;
        o.min_moves = 0;
        for (std::uint64_t seed : {11U, 12U}) {
          auto res = anneal(**model, o, seed);
          ASSERT_TRUE(res);
          EXPECT_LE(res->cost, greedy + 1e-9) << mission << " robots " << robots << " steps " << steps;
        }
      }
    }
  }
}

TEST_F(Annealer, GreedyStartIsNeverWorseThanGreedy) {
  PlaceRequest r = request("search");
  auto model = planner_->model_for(r);
  ASSERT_TRUE(model);
  AnnealOptions o = planner_->config().annealing;
  o.greedy_start = true;
  o.greedy_guard = false;
  auto res = anneal(**model, o, 5);
  ASSERT_TRUE(res);
  EXPECT_LE(res->cost, greedy_baseline(**model).cost + 1e-9);
}

TEST_F(Annealer, SameSeedSamePlacement) {
  PlaceRequest r = request("search");
  r.seed = 42;
  auto a = planner_->place(r);
  auto b = planner_->place(r);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->vertices, b->vertices);
  EXPECT_DOUBLE_EQ(a->cost, b->cost);
  // Also with the guard off (the placement is then the annealer's own).
  PlaceRequest q = request("search");
  q.seed = 42;
  auto model = planner_->model_for(q);
  ASSERT_TRUE(model);
  AnnealOptions o = planner_->config().annealing;
  o.greedy_guard = false;
  EXPECT_EQ(anneal(**model, o, 42)->placements, anneal(**model, o, 42)->placements);
  r.seed = 43;
  auto c = planner_->place(r);
  ASSERT_TRUE(c);
  EXPECT_NE(a->vertices, c->vertices);
}

TEST_F(Annealer, ReportedCostIsTheFullCost) {
  PlaceRequest r = request("protect");
  MissionFacts mf;
  auto model = planner_->model_for(r, &mf);
  ASSERT_TRUE(model);
  auto res = anneal(**model, planner_->config().annealing, 7);
  ASSERT_TRUE(res);
  EXPECT_NEAR(res->cost, (*model)->total(res->alloc), 1e-6);
  EXPECT_EQ(static_cast<int>(res->placements.size()),
            static_cast<int>(std::count(res->alloc.begin(), res->alloc.end(), 1)));
}

TEST_F(Annealer, BackboneJoinsOoiAndCommandCentre) {
  auto p = planner_->place(request("protect"));
  ASSERT_TRUE(p);
  ASSERT_FALSE(p->backbone.empty());
  EXPECT_EQ(p->backbone.front(), *p->ooi_vertex);
  for (std::size_t i = 0; i + 1 < p->backbone.size(); ++i) {
    const double d = planner_->distance_m(p->backbone[i], p->backbone[i + 1]);
    EXPECT_GT(d, 0.0);
  }
}

TEST_F(Annealer, CancelAndDeadline) {
  PlaceRequest r = request("search");
  r.stop.cancel = [] { return true; };
  auto cancelled = planner_->place(r);
  ASSERT_FALSE(cancelled);
  EXPECT_EQ(cancelled.error().kind, SpareError::Kind::kCancelled);
  r.stop.cancel = nullptr;
  r.stop.deadline = std::chrono::steady_clock::now();
  auto late = planner_->place(r);
  ASSERT_TRUE(late);
  EXPECT_TRUE(late->deadline_reached);
  EXPECT_FALSE(late->vertices.empty());
}

// The greedy baseline caches each vertex's delta and refreshes only the vertices an addition
// can affect; it must pick exactly what the plain rule (rescan every vertex) picks.
TEST_F(Annealer, CachedGreedyEqualsRescanningGreedy) {
  for (const char* mission : {"search", "protect"}) {
    for (const int robots : {3, 30, 80}) {
      const auto model = model_of(mission, robots);
      ASSERT_TRUE(model);
      const CostModel& m = *model;
      Allocation a(m, std::vector<std::uint8_t>(static_cast<std::size_t>(m.size()), 0));
      while (true) {
        int best = -1;
        double best_d = -1e-9;
        for (int v = 0; v < m.size(); ++v) {
          if (a.allocated(v)) continue;
          const double d = a.delta_toggle(v);
          if (d < best_d) {
            best_d = d;
            best = v;
          }
        }
        if (best < 0) break;
        a.toggle(best);
      }
      const AnnealResult g = greedy_baseline(m);
      EXPECT_EQ(g.alloc, a.flags()) << mission << " robots " << robots;
      EXPECT_NEAR(g.cost, m.total(a.flags()), 1e-6);
    }
  }
}

// The window descent and the local search start from the annealer's (and the greedy guard's)
// best allocation, consume the random stream only after the annealing, and never accept a
// worse allocation: with the same seed they can only lower the cost of what the annealing
// and the guard reach alone.
TEST_F(Annealer, LocalSearchNeverRaisesTheCost) {
  for (const char* mission : {"search", "protect"}) {
    PlaceRequest r = request(mission);
    auto model = planner_->model_for(r);
    ASSERT_TRUE(model);
    AnnealOptions full = planner_->config().annealing;
    full.window_size = 5;
    full.kicks_per_robot = 3.0;
    AnnealOptions no_kicks = full;
    no_kicks.kicks_per_robot = 0.0;
    AnnealOptions none = full;
    none.window_size = 0;
    for (const bool guard : {true, false}) {
      full.greedy_guard = no_kicks.greedy_guard = none.greedy_guard = guard;
      for (std::uint64_t seed : {1U, 2U, 3U, 4U}) {
        const double c_none = anneal(**model, none, seed)->cost;
        const double c_windows = anneal(**model, no_kicks, seed)->cost;
        auto res = anneal(**model, full, seed);
        ASSERT_TRUE(res);
        EXPECT_LE(c_windows, c_none + 1e-9) << mission << " seed " << seed;
        EXPECT_LE(res->cost, c_none + 1e-9) << mission << " seed " << seed;
        EXPECT_NEAR(res->cost, (*model)->total(res->alloc), 1e-6);
      }
    }
  }
}

// A kick's descent stops when a window takes the allocation back to where the kick started
// (baselines.cpp, Journal): whatever window size and however many kicks, the kicks keep the
// tracked cost exact (the undo restores the allocation toggle for toggle), never end above
// the annealing's (and the guard's) result they start from, and stay reproducible for a seed.
TEST_F(Annealer, KicksStoppingAtTheirStartStayExactAndNeverRaiseTheCost) {
  for (const char* mission : {"search", "protect"}) {
    PlaceRequest r = request(mission);
    r.robots = 40;
    auto model = planner_->model_for(r);
    ASSERT_TRUE(model);
    const CostModel& m = **model;
    for (const int window : {2, 3, 4, 5}) {
      AnnealOptions none = planner_->config().annealing;
      none.window_size = 0;  // no windows and no kicks: what the kicks start from
      AnnealOptions many = none;
      many.window_size = window;
      many.kicks_per_robot = 12.0;
      for (std::uint64_t seed : {5U, 6U}) {
        const double c_none = anneal(m, none, seed)->cost;
        auto a = anneal(m, many, seed);
        auto b = anneal(m, many, seed);
        ASSERT_TRUE(a && b);
        EXPECT_LE(a->cost, c_none + 1e-9) << mission << " window " << window << " seed " << seed;
        EXPECT_NEAR(a->cost, m.total(a->alloc), 1e-6);
        EXPECT_EQ(a->alloc, b->alloc) << mission << " window " << window << " seed " << seed;
      }
    }
  }
}

// min_kick_moves is a budget by TG size: the local search goes on past kicks_per_robot x N_R
// kicks until it made that many toggles. So a small TG with few robots gets at least the
// floor, the result stays reproducible, exact and no worse than the annealing without kicks;
// with kicks_per_robot 0 there is no local search, whatever the floor.
TEST_F(Annealer, KickFloorExtendsTheLocalSearchReproducibly) {
  for (const char* mission : {"search", "protect"}) {
    const auto model = model_of(mission, 8);
    ASSERT_TRUE(model);
    const CostModel& m = *model;
    AnnealOptions none = planner_->config().annealing;
    none.window_size = 0;  // no windows and no kicks: what the kicks start from
    AnnealOptions few = planner_->config().annealing;
    few.kicks_per_robot = 0.5;  // 4 kicks for 8 robots
    few.min_kick_moves = 0;
    AnnealOptions floored = few;
    floored.min_kick_moves = 60000;
    AnnealOptions off = floored;
    off.kicks_per_robot = 0.0;
    AnnealOptions off_no_floor = off;
    off_no_floor.min_kick_moves = 0;
    for (std::uint64_t seed : {1U, 2U}) {
      auto a = anneal(m, few, seed);
      auto b = anneal(m, floored, seed);
      auto b2 = anneal(m, floored, seed);
      auto c = anneal(m, off, seed);
      auto c0 = anneal(m, off_no_floor, seed);
      ASSERT_TRUE(a && b && b2 && c && c0);
      EXPECT_LT(a->moves, floored.min_kick_moves) << mission << " seed " << seed;
      EXPECT_GE(b->moves, floored.min_kick_moves) << mission << " seed " << seed;
      EXPECT_EQ(b->alloc, b2->alloc) << mission << " seed " << seed;
      EXPECT_NEAR(b->cost, m.total(b->alloc), 1e-6);
      EXPECT_LE(b->cost, anneal(m, none, seed)->cost + 1e-9) << mission << " seed " << seed;
      EXPECT_EQ(c->alloc, c0->alloc) << mission << " seed " << seed;
      EXPECT_EQ(c->moves, c0->moves) << mission << " seed " << seed;
    }
  }
}

// The annealer ends with the window descent; run to convergence, it leaves no window (a
// robot's vertex and its nearest vertices) with a cheaper subset: checked by brute force on
// the full cost.
TEST_F(Annealer, WindowDescentLeavesNoCheaperWindow) {
  PlaceRequest r = request("search");
  auto model = planner_->model_for(r);
  ASSERT_TRUE(model);
  const CostModel& m = **model;
  AnnealOptions o = planner_->config().annealing;
  o.window_size = 3;
  o.window_passes = 1000;
  o.kicks_per_robot = 0.0;
  auto res = anneal(m, o, 9);
  ASSERT_TRUE(res);
  const double base = m.total(res->alloc);
  int windows = 0;
  for (const int c : res->placements) {
    std::vector<int> w{c};
    for (const CostModel::Near& nb : m.near(c)) {
      if (w.size() >= 3) break;
      w.push_back(nb.v);
    }
    for (unsigned mask = 1; mask < (1U << w.size()); ++mask) {
      std::vector<std::uint8_t> alt = res->alloc;
      for (std::size_t b = 0; b < w.size(); ++b) {
        if ((mask >> b) & 1U) alt[static_cast<std::size_t>(w[b])] ^= 1;
      }
      EXPECT_GE(m.total(alt), base - 1e-6) << "window of " << c << " mask " << mask;
    }
    ++windows;
  }
  EXPECT_GT(windows, 0);
}

// The coverage windows (annealer.hpp) run last; to convergence, they leave no vertex that no
// robot sees whose window (it, the robots nearest it, its nearest free vertices) has a
// cheaper subset: checked by brute force on the full cost. An unseen vertex cheaper than a
// robot (a low c5_uncovered_cost) leaves some of the office unseen.
TEST_F(Annealer, CoverageWindowsLeaveNoCheaperWindowAroundAnUnseenVertex) {
  int windows = 0;
  for (const double unseen_cost : {1.0, 2.5}) {
    CostParams params = planner_->config().costs;
    params.c5_uncovered_cost = unseen_cost;
    params.desired_robots = 20;
    MissionFacts mf;
    mf.sees = &planner_->visibility().sees;
    const CostModel m(planner_->graph(), planner_->facts(), planner_->config().missions.at("search"), params, mf);
    AnnealOptions o = planner_->config().annealing;
    o.kicks_per_robot = 0.0;
    o.window_passes = 1000;
    o.coverage_window_size = 5;
    o.coverage_window_robots = 2;
    auto res = anneal(m, o, 4);
    ASSERT_TRUE(res);
    const auto& a = res->alloc;
    const double base = m.total(a);
    for (int x = 0; x < m.size(); ++x) {
      bool seen = a[static_cast<std::size_t>(x)] != 0;
      for (const int u : m.seen_from(x)) seen = seen || a[static_cast<std::size_t>(u)] != 0;
      if (seen) continue;
      std::vector<int> w{x};
      for (const CostModel::Near& nb : m.near(x)) {
        if (w.size() > 2) break;
        if (a[static_cast<std::size_t>(nb.v)] != 0) w.push_back(nb.v);
      }
      for (const CostModel::Near& nb : m.near(x)) {
        if (w.size() >= 5) break;
        if (a[static_cast<std::size_t>(nb.v)] == 0) w.push_back(nb.v);
      }
      for (unsigned mask = 1; mask < (1U << w.size()); ++mask) {
        std::vector<std::uint8_t> alt = a;
        for (std::size_t b = 0; b < w.size(); ++b) {
          if ((mask >> b) & 1U) alt[static_cast<std::size_t>(w[b])] ^= 1;
        }
        EXPECT_GE(m.total(alt), base - 1e-6) << "unseen cost " << unseen_cost << " window of " << x << " mask " << mask;
      }
      ++windows;
    }
  }
  EXPECT_GT(windows, 0);  // some vertex was left unseen, so the check checked something
}

// The single-move descent (polish) re-evaluates a vertex, or a robot's relocations, only when
// a move since their last evaluation reached them (or the count crossed N_R*); skipping the
// others must not leave an improving move behind. Without windows the annealer ends on the
// polished annealing or the polished greedy allocation: no toggle and no relocation of a
// robot to a vertex near it lowers the full cost.
TEST_F(Annealer, PolishLeavesNoImprovingToggleOrRelocation) {
  for (const char* mission : {"search", "protect"}) {
    for (const int robots : {10, 30, 80}) {
      const auto model = model_of(mission, robots);
      ASSERT_TRUE(model);
      const CostModel& m = *model;
      AnnealOptions o = planner_->config().annealing;
      o.window_size = 0;  // no windows, no kicks: the result is a polished allocation
      for (const bool guard : {true, false}) {
        o.greedy_guard = guard;
        auto res = anneal(m, o, 3);
        ASSERT_TRUE(res);
        const double base = m.total(res->alloc);
        std::vector<std::uint8_t> alt = res->alloc;
        for (int v = 0; v < m.size(); ++v) {
          alt[static_cast<std::size_t>(v)] ^= 1;
          EXPECT_GE(m.total(alt), base - 1e-6) << mission << " robots " << robots << " toggle " << v;
          alt[static_cast<std::size_t>(v)] ^= 1;
        }
        for (const int u : res->placements) {
          alt[static_cast<std::size_t>(u)] = 0;
          for (const CostModel::Near& nb : m.near(u)) {
            if (alt[static_cast<std::size_t>(nb.v)] != 0) continue;
            alt[static_cast<std::size_t>(nb.v)] = 1;
            EXPECT_GE(m.total(alt), base - 1e-6) << mission << " robots " << robots << " " << u << " -> " << nb.v;
            alt[static_cast<std::size_t>(nb.v)] = 0;
          }
          alt[static_cast<std::size_t>(u)] = 1;
        }
      }
    }
  }
}

// Allocation keeps, for every vertex, its robots within c5's horizon counted per c5 level
// with a bit per non-empty level and one for its own flag, and each vertex's seen count
// (packed with its own flag), incrementally. Through a long random walk of toggles on the office's TG, in both
// missions, every toggle delta must equal that of an allocation rebuilt from the same flags
// and the full recomputation (and so must a relocation's, delta_relocate, onto each free
// vertex next to a robot), and the tracked cost must stay exact.
TEST_F(Annealer, IncrementalBookkeepingMatchesARebuiltAllocation) {
  for (const char* mission : {"search", "protect"}) {
    const auto model = model_of(mission, 30);
    ASSERT_TRUE(model);
    const CostModel& m = *model;
    const int n = m.size();
    Allocation a(m, std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0));
    Rng rng = make_rng(17, "bookkeeping");
    int checked = 0;
    for (int step = 0; step < 3000; ++step) {
      // Mostly near a robot (dense neighbourhoods: many nearest robots change), sometimes anywhere.
      int v = static_cast<int>(rng() % static_cast<std::uint64_t>(n));
      if (a.count() > 0 && rng() % 2 == 0) {
        for (int u = 0; u < n; ++u) {
          if (a.allocated(u) && !m.near(u).empty()) {
            v = m.near(u)[rng() % m.near(u).size()].v;
            if (rng() % 3 == 0) break;
          }
        }
      }
      a.toggle(v);
      if (step % 100 != 99) continue;
      ASSERT_NEAR(a.cost(), m.total(a.flags()), 1e-6) << mission << " step " << step;
      const Allocation rebuilt(m, a.flags());
      for (int x = 0; x < n; ++x) {
        std::vector<std::uint8_t> alt = a.flags();
        alt[static_cast<std::size_t>(x)] ^= 1;
        const double full = m.total(alt) - m.total(a.flags());
        EXPECT_NEAR(a.delta_toggle(x), full, 1e-6) << mission << " step " << step << " vertex " << x;
        EXPECT_NEAR(rebuilt.delta_toggle(x), full, 1e-6) << mission << " step " << step << " vertex " << x;
        ++checked;
        // A relocation of a robot onto x (the coverage counts and nearest robots of both ends).
        if (a.allocated(x)) continue;
        for (const CostModel::Near& nb : m.near(x)) {
          if (!a.allocated(nb.v)) continue;
          alt[static_cast<std::size_t>(nb.v)] = 0;
          EXPECT_NEAR(a.delta_relocate(nb.v, x), m.total(alt) - m.total(a.flags()), 1e-6)
              << mission << " step " << step << " robot " << nb.v << " to " << x;
          break;
        }
      }
    }
    EXPECT_GT(checked, 0);
  }
}

// The partition crossover takes each place where two allocations differ from the parent
// cheaper there. Two copies of a local minimum, each with a different robot removed far from
// the other (each removal uphill): the child must be the local minimum itself, the removal
// of one parent undone with the other's robot and the other's removal left out.
TEST_F(Annealer, CrossoverTakesEachPlaceFromTheParentCheaperThere) {
  for (const char* mission : {"search", "protect"}) {
    const auto model = model_of(mission, 30);
    ASSERT_TRUE(model);
    const CostModel& m = *model;
    auto best = anneal(m, planner_->config().annealing, 3);
    ASSERT_TRUE(best);
    const Allocation a(m, best->alloc);
    // The pair of robots farthest apart whose removal is uphill and that neither are near
    // nor see each other.
    int x = -1;
    int y = -1;
    for (const int u : best->placements) {
      for (const int v : best->placements) {
        if (u >= v || !(a.delta_toggle(u) > 1e-6) || !(a.delta_toggle(v) > 1e-6)) continue;
        const auto listed = [](const auto& list, int w) { return std::find(list.begin(), list.end(), w) != list.end(); };
        bool near = false;
        for (const CostModel::Near& nb : m.near(u)) near = near || nb.v == v;
        if (near || listed(m.sees(u), v) || listed(m.sees(v), u)) continue;
        if (x < 0 || planner_->distance_m(u, v) > planner_->distance_m(x, y)) {
          x = u;
          y = v;
        }
      }
    }
    ASSERT_GE(x, 0) << mission;
    ASSERT_GT(planner_->distance_m(x, y), 4.0 * planner_->config().costs.sensor_range_m) << mission;
    std::vector<std::uint8_t> without_x = best->alloc;
    std::vector<std::uint8_t> without_y = best->alloc;
    without_x[static_cast<std::size_t>(x)] = 0;
    without_y[static_cast<std::size_t>(y)] = 0;
    for (const auto& [p, q] : {std::pair{without_x, without_y}, std::pair{without_y, without_x}}) {
      auto child = crossover(m, p, q);
      ASSERT_TRUE(child);
      EXPECT_EQ(child->alloc, best->alloc) << mission;
      EXPECT_NEAR(child->cost, best->cost, 1e-6) << mission;
    }
  }
}

// Between any two results: the child is exact, never above the cheaper parent, and equal to
// both wherever they agree; allocations of the wrong size are a typed error.
TEST_F(Annealer, CrossoverIsNeverAboveTheCheaperParentAndKeepsWhatTheyShare) {
  for (const char* mission : {"search", "protect"}) {
    const auto model = model_of(mission, 30);
    ASSERT_TRUE(model);
    const CostModel& m = *model;
    AnnealOptions quick = planner_->config().annealing;
    quick.kicks_per_robot = 0.5;
    quick.min_kick_moves = 0;
    for (std::uint64_t seed : {1U, 3U, 5U}) {
      auto p = anneal(m, quick, seed);
      auto q = anneal(m, quick, seed + 1);
      ASSERT_TRUE(p && q);
      auto child = crossover(m, p->alloc, q->alloc);
      ASSERT_TRUE(child);
      EXPECT_NEAR(child->cost, m.total(child->alloc), 1e-6);
      EXPECT_LE(child->cost, std::min(p->cost, q->cost) + 1e-9) << mission << " seed " << seed;
      for (int v = 0; v < m.size(); ++v) {
        const auto sv = static_cast<std::size_t>(v);
        if (p->alloc[sv] == q->alloc[sv]) {
          EXPECT_EQ(child->alloc[sv], p->alloc[sv]) << mission << " vertex " << v;
        }
      }
    }
    auto bad = crossover(m, std::vector<std::uint8_t>(3, 0), std::vector<std::uint8_t>(static_cast<std::size_t>(m.size()), 0));
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().kind, SpareError::Kind::kBadRequest);
  }
}

// crossover_parents > 1 (annealing runs combined by the crossover): the same seed gives the
// same placement, the cost is exact and no worse than greedy, and cancel and deadline still
// stop it (cancel: kCancelled; deadline: the best so far).
TEST_F(Annealer, CrossoverParentsStayReproducibleExactAndStoppable) {
  for (const char* mission : {"search", "protect"}) {
    const auto model = model_of(mission, 30);
    ASSERT_TRUE(model);
    const CostModel& m = *model;
    AnnealOptions o = planner_->config().annealing;
    o.crossover_parents = 3;
    const double greedy = greedy_baseline(m).cost;
    for (std::uint64_t seed : {1U, 2U}) {
      auto a = anneal(m, o, seed);
      auto b = anneal(m, o, seed);
      ASSERT_TRUE(a && b);
      EXPECT_EQ(a->alloc, b->alloc) << mission << " seed " << seed;
      EXPECT_NEAR(a->cost, m.total(a->alloc), 1e-6);
      EXPECT_LE(a->cost, greedy + 1e-9) << mission << " seed " << seed;
    }
    auto cancelled = anneal(m, o, 1, StopWhen{std::nullopt, [] { return true; }});
    ASSERT_FALSE(cancelled);
    EXPECT_EQ(cancelled.error().kind, SpareError::Kind::kCancelled);
    auto late = anneal(m, o, 1, StopWhen{std::chrono::steady_clock::now(), nullptr});
    ASSERT_TRUE(late);
    EXPECT_TRUE(late->deadline_reached);
    EXPECT_NEAR(late->cost, m.total(late->alloc), 1e-6);
  }
}

// The shipped pipeline's shape (crossover_parents 2, child_rounds 2 on 2 copies): the
// placement depends on the seed alone, not on how many threads run the parents and the
// copies, and stays exact and no worse than greedy.
AnnealOptions parallel_pipeline(AnnealOptions o) {
  o.crossover_parents = 2;
  o.parent_kick_share = 0.5;
  o.child_rounds = 2;
  o.child_copies = 2;
  o.child_kick_share = 0.25;
  return o;
}

TEST_F(Annealer, ThreadsChangeNoPlacement) {
  for (const bool greedy_parent : {false, true}) {
    for (const char* mission : {"search", "protect"}) {
      for (const int robots : {10, 30}) {
        const auto model = model_of(mission, robots);
        ASSERT_TRUE(model);
        const CostModel& m = *model;
        AnnealOptions o = parallel_pipeline(planner_->config().annealing);
        o.greedy_parent = greedy_parent;
        const double greedy = greedy_baseline(m).cost;
        for (std::uint64_t seed : {1U, 2U, 3U}) {
          const std::string what = std::string(mission) + " robots " + std::to_string(robots) + " seed " +
                                   std::to_string(seed) + (greedy_parent ? " greedy parent" : "");
          o.threads = 1;
          auto one = anneal(m, o, seed);
          ASSERT_TRUE(one);
          for (const int threads : {2, 3, 2}) {
            o.threads = threads;
            auto more = anneal(m, o, seed);
            ASSERT_TRUE(more);
            EXPECT_EQ(more->alloc, one->alloc) << what << " threads " << threads;
            EXPECT_EQ(more->cost, one->cost);
          }
          EXPECT_NEAR(one->cost, m.total(one->alloc), 1e-6);
          EXPECT_LE(one->cost, greedy + 1e-9) << what;
          EXPECT_GT(one->critical_cpu_ms, 0.0);
        }
      }
    }
  }
}

// greedy_parent: the last parent anneals from the greedy allocation, so even without the
// guard the result is never above the greedy baseline (that parent never ends above its
// start, the crossover never above its cheapest input), for any seed, robot count and
// schedule; the same seed gives the same placement, its cost exact (with the count term
// on: the greedy fill stops where one more robot would cost more than it saves).
TEST_F(Annealer, GreedyParentIsNeverAboveGreedyAndReproducible) {
  for (const char* mission : {"search", "protect"}) {
    for (const int robots : {3, 12, 45}) {
      const auto model = model_of(mission, robots);
      ASSERT_TRUE(model);
      const CostModel& m = *model;
      ASSERT_NE(m.weights()[9], 0.0);  // w10: the count term is on
      const double greedy = greedy_baseline(m).cost;
      for (const int steps : {2, 60}) {
        AnnealOptions o = parallel_pipeline(planner_->config().annealing);
        o.greedy_parent = true;
        o.greedy_guard = false;
        o.cooling_steps = steps;
        o.min_moves = 0;
        for (std::uint64_t seed : {11U, 12U}) {
          const std::string what = std::string(mission) + " robots " + std::to_string(robots) + " steps " +
                                   std::to_string(steps) + " seed " + std::to_string(seed);
          auto a = anneal(m, o, seed);
          auto b = anneal(m, o, seed);
          ASSERT_TRUE(a && b) << what;
          EXPECT_EQ(a->alloc, b->alloc) << what;
          EXPECT_NEAR(a->cost, m.total(a->alloc), 1e-6) << what;
          EXPECT_LE(a->cost, greedy + 1e-9) << what;
        }
      }
    }
  }
}

// On worker threads the stages see the deadline and a flag the caller's thread raises: the
// cancel callback is only ever called from the thread that called anneal, which then returns
// kCancelled; a deadline gives the best so far, exact.
TEST_F(Annealer, WorkersStopWithTheCallerAndNeverCallItsCancel) {
  const auto model = model_of("search", 30);
  ASSERT_TRUE(model);
  const CostModel& m = *model;
  AnnealOptions o = parallel_pipeline(planner_->config().annealing);
  o.threads = 2;
  const std::thread::id caller = std::this_thread::get_id();
  for (const int calls_before_cancel : {0, 3, 30, 300}) {
    std::atomic<int> calls{0};
    std::atomic<int> foreign{0};
    const auto cancel = [&] {
      if (std::this_thread::get_id() != caller) foreign.fetch_add(1);
      return calls.fetch_add(1) >= calls_before_cancel;
    };
    auto r = anneal(m, o, 1, StopWhen{std::nullopt, cancel});
    EXPECT_EQ(foreign.load(), 0) << "after " << calls_before_cancel;
    // Late enough, the run may end before the cancel fires; never an allocation afterwards.
    if (!r) {
      EXPECT_EQ(r.error().kind, SpareError::Kind::kCancelled);
    } else {
      EXPECT_NEAR(r->cost, m.total(r->alloc), 1e-6);
    }
    if (calls_before_cancel == 0) {
      EXPECT_FALSE(r);
    }
  }
  for (const int ms : {0, 1}) {
    auto late = anneal(m, o, 1, StopWhen{std::chrono::steady_clock::now() + std::chrono::milliseconds(ms), nullptr});
    ASSERT_TRUE(late);
    EXPECT_NEAR(late->cost, m.total(late->alloc), 1e-6);
    EXPECT_EQ(static_cast<int>(late->placements.size()),
              static_cast<int>(std::count(late->alloc.begin(), late->alloc.end(), std::uint8_t{1})));
    if (ms == 0) {
      EXPECT_TRUE(late->deadline_reached);
    }
  }
}

TEST_F(Annealer, BadRequestsAreTypedErrors) {
  PlaceRequest r = request("protect");
  r.ooi_m.reset();
  auto no_ooi = planner_->place(r);
  ASSERT_FALSE(no_ooi);
  EXPECT_EQ(no_ooi.error().kind, SpareError::Kind::kBadRequest);
  r = request("dance");
  auto unknown = planner_->place(r);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("dance"), std::string::npos);
}

}  // namespace
}  // namespace centibots::spare
