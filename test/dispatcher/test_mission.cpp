// End-to-end invariants of the sans-IO loop: every strategy in every mode completes every job
// once, never faster than the lower bound; killed robots lose no job; runs are reproducible.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "centibots/dispatch/lower_bound.hpp"
#include "fixtures.hpp"
#include "mission_sim.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;

std::vector<Job> rooms() {
  // A 10 x 6 grid of jobs 3 m apart, the start at one corner.
  std::vector<Job> jobs;
  JobId id = 0;
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 10; ++x) jobs.push_back(job_at(id++, 2.0 + 3.0 * x, 2.0 + 3.0 * y));
  }
  return jobs;
}

testing::SimParams params(StrategyKind s, DispatchMode m, std::size_t robots) {
  testing::SimParams p;
  p.robots = robots;
  p.config.strategy = s;
  p.config.mode = m;
  p.config.requeue_after_s = 15.0;
  p.config.auction.timeout_s = 1.0;
  return p;
}

double bound(const std::vector<Job>& jobs, const testing::SimParams& p) {
  LowerBoundInput in;
  in.start_m = p.config.start_m;
  in.jobs = jobs;
  in.robots = p.robots;
  in.speed_mps = p.speed_mps;
  in.rotation_s = p.rotation_s;
  return mission_lower_bound(in, EuclideanTravelCost{})->bound_s;
}

void expect_each_job_once(const std::vector<Job>& jobs, const testing::SimResult& r) {
  std::set<JobId> seen;
  for (const auto& c : r.completions) EXPECT_TRUE(seen.insert(c.job).second) << c.job;
  EXPECT_EQ(seen.size(), jobs.size());
}

TEST(Mission, EveryStrategyAndModeCompletesEveryJobOnceAboveTheBound) {
  const auto jobs = rooms();
  for (auto s : {StrategyKind::closest, StrategyKind::farthest, StrategyKind::clustering,
                 StrategyKind::partition}) {
    for (auto m : {DispatchMode::managed, DispatchMode::auction,
                   DispatchMode::auction_as_managed}) {
      const auto p = params(s, m, 6);
      const auto r = testing::run_mission(jobs, p);
      SCOPED_TRACE(std::string(to_string(s)) + "/" + std::string(to_string(m)));
      ASSERT_TRUE(r.all_done);
      expect_each_job_once(jobs, r);
      EXPECT_GE(r.completion_s, bound(jobs, p));
    }
  }
}

TEST(Mission, KilledRobotsLoseNoJob) {
  const auto jobs = rooms();
  for (auto m : {DispatchMode::managed, DispatchMode::auction}) {
    auto p = params(StrategyKind::partition, m, 8);
    p.killed = {1, 4, 6};
    p.kill_at_s = 20.0;
    const auto r = testing::run_mission(jobs, p);
    ASSERT_TRUE(r.all_done) << to_string(m);
    expect_each_job_once(jobs, r);
    EXPECT_GT(r.stats.requeued_jobs, 0U);
  }
}

TEST(Mission, SameInputSameRecord) {
  const auto jobs = rooms();
  const auto p = params(StrategyKind::clustering, DispatchMode::auction, 5);
  const auto a = testing::run_mission(jobs, p);
  const auto b = testing::run_mission(jobs, p);
  ASSERT_EQ(a.completions.size(), b.completions.size());
  for (std::size_t i = 0; i < a.completions.size(); ++i) {
    EXPECT_EQ(a.completions[i].job, b.completions[i].job);
    EXPECT_EQ(a.completions[i].robot, b.completions[i].robot);
    EXPECT_DOUBLE_EQ(a.completions[i].time_s, b.completions[i].time_s);
  }
}

// Informational, no threshold: completion / lower bound per strategy with a crude congestion
// model; the mission benchmark measures this properly on the building.
TEST(Mission, ReportsRatiosWithAndWithoutCongestion) {
  const auto jobs = rooms();
  for (bool congestion : {false, true}) {
    for (auto s : {StrategyKind::closest, StrategyKind::farthest, StrategyKind::clustering,
                   StrategyKind::partition}) {
      auto p = params(s, DispatchMode::managed, 12);
      p.congestion = congestion;
      const auto r = testing::run_mission(jobs, p);
      ASSERT_TRUE(r.all_done);
      std::printf("congestion=%d strategy=%-10s completion_s=%7.2f ratio=%.3f\n",
                  congestion ? 1 : 0, std::string(to_string(s)).c_str(), r.completion_s,
                  r.completion_s / bound(jobs, p));
    }
  }
}

}  // namespace
}  // namespace centibots::dispatch
