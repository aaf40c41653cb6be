#pragma once
// Task allocation strategies and the robots' preference function (paper 4.1, 4.2).
// One ranking function serves three callers: a robot ranking the open jobs for its bid
// (auction mode), the dispatcher ranking on a robot's behalf (auction-as-managed), and the
// dispatcher choosing one job (managed mode: the front of the ranking).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

enum class StrategyKind : std::uint8_t {
  closest,     ///< expand from the start: the job closest to the robot (paper 4.1)
  farthest,    ///< the job farthest from the robot (paper 4.1)
  clustering,  ///< farthest for the first job, closest for follow-ons (paper 4.1)
  partition,   ///< ours: own region of a balanced k-medoids partition, see partition.hpp
};
std::string_view to_string(StrategyKind kind);

/// Why a job sits where it does in a ranking; tests assert it, logs print it.
enum class ChoiceReason : std::uint8_t {
  closest,             ///< closest strategy
  farthest,            ///< farthest strategy
  first_job_farthest,  ///< clustering, the robot's first job
  follow_on_closest,   ///< clustering, a later job
  home_region,         ///< partition: a job of the robot's own region, nearest first
  stolen,              ///< partition: the own region is empty; nearest job of another region
  nearby,              ///< an idle robot's nearby claim
  replacement,         ///< a replace job, which goes before everything (protect stage)
};
std::string_view to_string(ChoiceReason reason);

struct RankedJob {
  JobId job = 0;
  double cost_m = 0.0;  ///< travel from the robot to the job
  ChoiceReason reason = ChoiceReason::closest;
};

/// What a robot (or the dispatcher on its behalf) knows when it ranks jobs.
struct PreferenceInput {
  Point2 position_m;
  double battery = 1.0;         ///< charge in [0, 1]
  std::uint32_t jobs_done = 0;  ///< 0 means the next job is the robot's first
  /// Partition strategy: the open jobs of the robot's own region in planned tour order (from
  /// the dispatcher's offer).
  std::vector<JobId> home_jobs;
  /// Partition strategy: when set, the only jobs outside the own region the robot may take.
  std::optional<std::vector<JobId>> stealable;
};

struct PreferenceParams {
  StrategyKind strategy = StrategyKind::clustering;
  /// Distance a full charge drives; when set, jobs beyond battery * range are left out.
  std::optional<double> full_charge_range_m;
  /// Keep only the best n (bids stay small on a shared 11 Mbps channel, paper 4.2).
  std::optional<std::size_t> max_ranked;
};

/// The preference function: the open jobs ranked for one robot, best first. Unreachable jobs
/// (infinite cost) and jobs beyond the battery's range are left out. Ties go to the lower id.
std::vector<RankedJob> rank_jobs(const PreferenceInput& robot, const std::vector<Job>& open,
                                 const PreferenceParams& params, const TravelCost& cost);

/// The front of rank_jobs: the managed-mode choice. nullopt when nothing is reachable.
std::optional<RankedJob> choose_job(const PreferenceInput& robot, const std::vector<Job>& open,
                                    const PreferenceParams& params, const TravelCost& cost);

/// Nearby jobs for idle robots (paper 4.2): the closest known open job within radius_m, which
/// the robot may take at once and claim later (no round trip to the dispatcher).
std::optional<RankedJob> pick_nearby_job(const Point2& position_m,
                                         const std::vector<Job>& known_open, double radius_m,
                                         const TravelCost& cost);

}  // namespace centibots::dispatch
