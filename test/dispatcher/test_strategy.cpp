// Every strategy's choice on small hand-built job sets: which job, and why (paper 4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "centibots/dispatch/strategy.hpp"
#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;

// Robot at the origin; jobs on a line and one to the side:
//   1 at 1 m, 4 at 3 m, 2 at 5 m, 3 at 10 m.
std::vector<Job> line_jobs() {
  return {job_at(1, 1, 0), job_at(2, 5, 0), job_at(3, 10, 0), job_at(4, 0, 3)};
}

PreferenceInput at(double x, double y, std::uint32_t jobs_done = 0) {
  PreferenceInput in;
  in.position_m = {x, y};
  in.jobs_done = jobs_done;
  return in;
}

PreferenceParams with(StrategyKind s) {
  PreferenceParams p;
  p.strategy = s;
  return p;
}

std::vector<JobId> ids(const std::vector<RankedJob>& r) {
  std::vector<JobId> out;
  for (const auto& x : r) out.push_back(x.job);
  return out;
}

const EuclideanTravelCost kEuclid;

TEST(Strategy, ClosestTakesTheNearestJob) {
  const auto c = choose_job(at(0, 0), line_jobs(), with(StrategyKind::closest), kEuclid);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->job, 1U);
  EXPECT_EQ(c->reason, ChoiceReason::closest);
  EXPECT_DOUBLE_EQ(c->cost_m, 1.0);
  EXPECT_EQ(ids(rank_jobs(at(0, 0), line_jobs(), with(StrategyKind::closest), kEuclid)),
            (std::vector<JobId>{1, 4, 2, 3}));
}

TEST(Strategy, FarthestTakesTheFarthestJob) {
  const auto c = choose_job(at(0, 0), line_jobs(), with(StrategyKind::farthest), kEuclid);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->job, 3U);
  EXPECT_EQ(c->reason, ChoiceReason::farthest);
  EXPECT_EQ(ids(rank_jobs(at(0, 0), line_jobs(), with(StrategyKind::farthest), kEuclid)),
            (std::vector<JobId>{3, 2, 4, 1}));
}

TEST(Strategy, ClusteringGoesFarFirstThenStaysLocal) {
  const auto first = choose_job(at(0, 0, 0), line_jobs(), with(StrategyKind::clustering), kEuclid);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->job, 3U);
  EXPECT_EQ(first->reason, ChoiceReason::first_job_farthest);
  // After one job, from (6, 0): the closest is job 2 (1 m), not the far job 4 or 1.
  const auto next = choose_job(at(6, 0, 1), line_jobs(), with(StrategyKind::clustering), kEuclid);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->job, 2U);
  EXPECT_EQ(next->reason, ChoiceReason::follow_on_closest);
}

TEST(Strategy, PartitionPrefersTheOwnRegionThenSteals) {
  PreferenceInput in = at(0, 0, 3);
  in.home_jobs = {2, 3};
  const auto ranked = rank_jobs(in, line_jobs(), with(StrategyKind::partition), kEuclid);
  // Own region in nearest-first order, then the others nearest first.
  EXPECT_EQ(ids(ranked), (std::vector<JobId>{2, 3, 1, 4}));
  EXPECT_EQ(ranked[0].reason, ChoiceReason::home_region);
  EXPECT_EQ(ranked[2].reason, ChoiceReason::stolen);
  in.home_jobs.clear();
  const auto steal = choose_job(in, line_jobs(), with(StrategyKind::partition), kEuclid);
  ASSERT_TRUE(steal);
  EXPECT_EQ(steal->job, 1U);
  EXPECT_EQ(steal->reason, ChoiceReason::stolen);
}

TEST(Strategy, ReplaceJobsGoBeforeEverything) {
  auto jobs = line_jobs();
  jobs.push_back(job_at(9, 20, 0, JobKind::replace));
  for (auto s : {StrategyKind::closest, StrategyKind::farthest, StrategyKind::clustering,
                 StrategyKind::partition}) {
    const auto c = choose_job(at(0, 0), jobs, with(s), kEuclid);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->job, 9U) << to_string(s);
    EXPECT_EQ(c->reason, ChoiceReason::replacement);
  }
}

class Walled final : public TravelCost {
 public:
  double between_m(const Point2& a, const Point2& b) const override { return euclidean_m(a, b); }
  double to_job_m(const Point2& from, const Job& job) const override {
    return job.id == 1 ? std::numeric_limits<double>::infinity()
                       : euclidean_m(from, job.position_m);
  }
};

TEST(Strategy, UnreachableJobsAreNeverRanked) {
  const Walled walled;
  const auto c = choose_job(at(0, 0), line_jobs(), with(StrategyKind::closest), walled);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->job, 4U);  // job 1 is behind a wall
  EXPECT_EQ(rank_jobs(at(0, 0), line_jobs(), with(StrategyKind::closest), walled).size(), 3U);
}

TEST(Strategy, BatteryRangeLimitsTheChoice) {
  PreferenceInput in = at(0, 0);
  in.battery = 0.5;
  PreferenceParams p = with(StrategyKind::farthest);
  p.full_charge_range_m = 10.0;  // 5 m left: job 3 (10 m) is out of reach
  const auto c = choose_job(in, line_jobs(), p, kEuclid);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->job, 2U);
}

TEST(Strategy, TiesGoToTheLowerIdAndBidsCanBeShort) {
  const std::vector<Job> jobs{job_at(7, 2, 0), job_at(5, -2, 0), job_at(6, 0, 2)};
  PreferenceParams p = with(StrategyKind::closest);
  EXPECT_EQ(ids(rank_jobs(at(0, 0), jobs, p, kEuclid)), (std::vector<JobId>{5, 6, 7}));
  p.max_ranked = 2;
  EXPECT_EQ(rank_jobs(at(0, 0), jobs, p, kEuclid).size(), 2U);
  EXPECT_FALSE(choose_job(at(0, 0), {}, p, kEuclid).has_value());
}

TEST(Strategy, NearbyJobIsTheClosestWithinTheRadius) {
  const auto near = pick_nearby_job({4, 0}, line_jobs(), 2.0, kEuclid);
  ASSERT_TRUE(near);
  EXPECT_EQ(near->job, 2U);  // 1 m away; job 1 is 3 m away, beyond the radius
  EXPECT_EQ(near->reason, ChoiceReason::nearby);
  EXPECT_FALSE(pick_nearby_job({20, 20}, line_jobs(), 2.0, kEuclid).has_value());
}

}  // namespace
}  // namespace centibots::dispatch
