#pragma once
// Task resolution (paper, section 3.2): simulated annealing over allocations with the paper's
// linear cooling (T <- T - dt), a random start that respects the robot count when w10 != 0,
// n random picks per temperature, local deltas and acceptance with exp(-dC / T). Beyond the
// paper: a relocation move (a robot moves to a vertex near it, so N_R is kept and the search
// does not have to cross the w10 barrier twice), the best allocation seen is kept, a short
// steepest descent polishes the result, and the better of it and the polished greedy
// allocation goes through an exact window descent and an iterated local search (random local
// relocations, each followed by window descents around it, undone when worse). Good
// allocations often differ by robots shifted together (a chain along a corridor moving by
// one vertex), which costs a single-move search an uphill climb; on the benchmark maps these
// two lowered the cost more per millisecond than more annealing picks did (they do not reach
// the best of 20 runs 20x longer on every map). Last, windows centred on the vertices no robot
// sees (say, a robot off a junction and three onto the vertices around it, at once).
//
// With crossover_parents > 1 (the shipped config/spare/default.yaml: 2), several such
// annealings (the paper's algorithm, each on its own stream; with greedy_parent the last one
// from the greedy allocation instead of the random start) are the parents of a partition
// crossover, and the child goes through rounds of the local search on copies, crossed back.
// The cost is nearly a sum over places (with the count beyond N_R*, c10 adds w10 per robot
// wherever it is), and independent runs get different places right: on willow_garage the
// best of 20 long runs differs from a short run in groups of 10 to 14 vertices (8 robots
// placed, 6 removed in one group of cubicles), far beyond what a window or a kick moves,
// while the crossover takes each group from the run cheaper there. The parents and the
// copies run in parallel (threads), with the same placement for any thread count. Over 21
// seeds on the 12 benchmark maps, against one run: the sum of the median gaps to the best of
// 20 long runs 0.349 -> 0.152, seeds within 2 % 140 -> 181 of 252 (willow_garage's median
// gap 0.100 -> 0.034, ipa_lab_a's 0.083 -> 0.049), the critical path +7 % on willow_garage
// and up to +22 % on the small maps (two cores), twice the CPU time in all. Plus the
// baselines the paper compares against.
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "centibots/common/config.hpp"
#include "centibots/common/expected.hpp"
#include "centibots/spare/costs.hpp"
#include "centibots/spare/errors.hpp"

namespace centibots::spare {

struct AnnealOptions {
  int cooling_steps = 60;  ///< temperature levels from T0 down to 0
  /// picks per level are max(picks_per_vertex x n, min_moves / cooling_steps): small TGs get
  /// more picks
  int min_moves = 5000;
  /// the paper picks n vertices per level (1.0). We depart: 0.2 n, and the time saved goes to
  /// the local search at the end (kicks_per_robot 3 instead of 1). On the benchmark maps
  /// (scripts/bench/spare), at about the same CPU time, this put the seed-1 search cost
  /// within 2 % of the best of 20 long runs on 8 of 12 maps instead of 5 (the sum of the
  /// median gaps over 7 seeds fell from 0.55 to 0.38): the annealing finds the basin, the
  /// kicks shift robots in chains, which single picks at a low temperature rarely do. The
  /// schedule (linear, T0 from the start's uphill moves) and the picks are the paper's.
  double picks_per_vertex = 0.2;
  /// T0; when absent it is estimated so that an average uphill move is first accepted with
  /// probability initial_acceptance
  std::optional<double> initial_temperature;
  double initial_acceptance = 0.03;
  /// fraction of picks that relocate a robot to a vertex within c5's horizon
  double relocate_probability = 0.6;
  /// of those, the fraction that stays within c5's horizon (the rest jump anywhere)
  double relocate_local_fraction = 1.0;
  /// start from the greedy baseline instead of the paper's random start
  bool greedy_start = false;
  /// without a greedy start: the greedy allocation, polished, replaces the result when it is
  /// cheaper (so the result is never worse than greedy_baseline; skipped when the deadline
  /// cut the annealing short, which then returns its best so far)
  bool greedy_guard = true;
  bool polish = true;
  /// with polish: the final allocation's windows (a robot and its window_size - 1 nearest
  /// vertices along paths) are each set to their cheapest subset, window_passes times at
  /// most (later passes only near a change); 2^window_size toggles per window; 0 or 1 turns
  /// the window descent and the local search off
  int window_size = 4;
  int window_passes = 3;
  /// then kicks_per_robot x N_R iterations of the local search (see above and
  /// picks_per_vertex); 0: none (whatever min_kick_moves)
  double kicks_per_robot = 3.0;
  /// and more kicks until the local search made min_kick_moves toggles: a floor on the
  /// search's work, so a small TG gets about what a ~500-node one gets (kicks_per_robot alone
  /// gave nav2_depot's 19 robots 5,800 toggles, ipa_lab_a's 61 robots 10,500, the shipped
  /// office's 105 robots 17,800). Over 21 seeds on the benchmark maps, 20,000 lowered the sum
  /// of the median gaps to the best of 20 long runs from 0.50 to 0.37 (worst gaps 1.05 to
  /// 0.86), the office's search time stays under 5 ms. Counted in toggles, not time, so the
  /// same seed gives the same placement.
  long min_kick_moves = 20000;
  /// with windows, after the local search: windows centred on each vertex no robot sees (the
  /// vertex, the coverage_window_robots robots nearest it and its nearest free vertices,
  /// coverage_window_size in all; 2^size toggles each). Covering such a vertex can take a
  /// robot removed and several added around it at once, outside every robot's window. Over
  /// 21 seeds, 7 and 3 lowered willow_garage's median gap to the best of 20 long runs from
  /// 0.126 to 0.098 (worst 0.214 to 0.162) for +1.1 ms; the other maps leave few vertices
  /// unseen and did not change; 0 or 1: none
  int coverage_window_size = 7;
  int coverage_window_robots = 3;
  /// annealing runs, each from its own stream of the seed and with 1 / crossover_parents of
  /// the kicks (kicks_per_robot and min_kick_moves), combined by a partition crossover
  /// (detail::partition_crossover: where two runs differ, each place is taken from the run
  /// cheaper there), then the descents and the coverage windows once on the result. 1: a
  /// single run, as before. The result differs in many places from a single run's: on
  /// willow_garage, whose coverage needs 150 robots for N_R* = 62, two runs differ in ~100
  /// vertices. Over 31 seeds (mean search cost; ms on a loaded machine), 1 / 3 / 4 runs:
  /// willow_garage 1965 / 1896 / 1887 (6.5 / 9.2 / 11 ms), ipa_lab_a -374 / -388 / -390,
  /// the shipped office -1386 / -1391 / -1389. The annealing and the windows are paid per
  /// run, so 3 runs cost ~1.5x the CPU time of one. The shipped config runs 2 on two threads
  /// with the child rounds below (see the top of this file); 1 here (one thread) keeps the
  /// processes that read no spare config on the single run.
  int crossover_parents = 1;
  /// with crossover_parents > 1: the last parent anneals from the greedy allocation (T0 by
  /// initial_acceptance from that start) instead of the shared random start, the others from the
  /// paper's random start; its job also makes the greedy guard from the same fill, in place of
  /// the job beside the parents, so the critical path stays about the same. The two starts put
  /// different places right, and the crossover takes each from the parent cheaper there
  /// (ipa_lab_a's short runs mostly miss its best placement in one group of ~15 vertices, 8
  /// robots placed and 9 removed). Over 81 seeds on the 12 benchmark maps: the sum of the
  /// median gaps to the best of 20 long runs 0.170 -> 0.168, seeds within 2 % 675 -> 714 of 972
  /// (ipa_lab_a 12 -> 18 of 81, median 0.044 -> 0.039; willow_garage's median 0.059 -> 0.053;
  /// ipa_nlb's and ipa_office_f's medians rose, 0.006 -> 0.015 and 0.006 -> 0.012); over seeds
  /// 1-21 (scripts/bench/spare --seeds 21) 0.174 -> 0.158. Both parents from the greedy start
  /// (greedy_start): 0.180 and 373 of 492 over 41 seeds, against 0.175 and 346 (both random) and
  /// 0.160 and 362 (one of each). The other parent's run is as before, and the single run
  /// (crossover_parents 1) is unchanged.
  bool greedy_parent = false;
  /// with crossover_parents > 1: each parent's share of the kicks (kicks_per_robot and
  /// min_kick_moves); when absent, 1 / crossover_parents
  std::optional<double> parent_kick_share;
  /// with crossover_parents > 1: after the crossover, child_rounds rounds of the local search
  /// on child_copies copies of the child, each on its own stream with child_kick_share of the
  /// kicks, crossed back into the child (the copies run in parallel with threads > 1). Two
  /// kick searches from the same child end in different places (a kick is kept when it does
  /// not raise the cost, so each drifts its own way), and the crossover keeps each place from
  /// the copy cheaper there. 0 rounds: none. Over 21 seeds on the 12 benchmark maps, 2
  /// parents with half the kicks each, then: no rounds but the whole kicks per parent 0.188
  /// (sum of median gaps, as above), 1 round of 2 copies x 1/2 0.168, 2 rounds x 1/4 0.152,
  /// 3 rounds x 1/6 0.170; parents with 0.3 and 2 rounds x 0.35 0.178.
  int child_rounds = 0;
  int child_copies = 2;
  double child_kick_share = 0.25;
  /// threads for the parents, the greedy allocation beside them and the child's copies: the
  /// placement does not depend on it (each job has its own stream and the results are
  /// combined in a fixed order), only the time does (AnnealResult::critical_cpu_ms). Each
  /// stage ends when its slowest thread does: on a loaded machine a worker preempted in the
  /// middle of a stage holds the caller up (beside two twin processes on the 2 cores, the
  /// wall time was 2 to 5 times the critical path), so processes that share their cores keep 1
  int threads = 1;
};

void read_config(ConfigReader& reader, AnnealOptions& options);
void validate(const AnnealOptions& options, const std::string& path, ConfigErrors& errors);

struct StopWhen {
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< best-so-far is returned
  CancelFn cancel;                                                  ///< kCancelled is returned
};

struct AnnealResult {
  std::vector<std::uint8_t> alloc;  ///< 1 on allocated vertices
  std::vector<int> placements;      ///< the allocated vertex ids
  double cost = 0.0;                ///< C(alpha), fully recomputed
  long moves = 0;
  bool deadline_reached = false;
  /// thread CPU time along the longest thread of each parallel stage (AnnealOptions::threads)
  /// and the caller's thread elsewhere: the call's time on idle cores, unlike the caller's
  /// thread CPU time (which misses the workers) or the process's (which adds them up)
  double critical_cpu_ms = 0.0;
};

Expected<AnnealResult, SpareError> anneal(const CostModel& model, const AnnealOptions& options,
                                          std::uint64_t seed, const StopWhen& stop = {});

/// The paper's comparison: the mean cost of `samples` uniformly random allocations of
/// N_R* robots (and one of them as the allocation).
AnnealResult random_baseline(const CostModel& model, std::uint64_t seed, int samples = 20);

/// Adds the vertex with the best delta while it lowers the cost.
AnnealResult greedy_baseline(const CostModel& model);

/// The partition crossover of two allocations (AnnealOptions::crossover_parents): from the
/// cheaper one, each place where they differ set to the other's version when that lowers
/// the cost. Never above the cheaper parent; equal to both where they agree. kBadRequest when
/// an allocation's size is not the model's.
Expected<AnnealResult, SpareError> crossover(const CostModel& model, const std::vector<std::uint8_t>& a,
                                             const std::vector<std::uint8_t>& b);

}  // namespace centibots::spare
