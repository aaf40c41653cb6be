// End-to-end invariants of the sans-IO loop: every strategy in every mode completes every job
// once, never faster than the lower bound; killed robots lose no job; runs are reproducible.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <sstream>

#include "centibots/dispatch/completion_csv.hpp"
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
    for (auto m :
         {DispatchMode::managed, DispatchMode::auction, DispatchMode::auction_as_managed}) {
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

TEST(Mission, CompletionRecordIsAPlottableCsv) {
  const auto jobs = rooms();
  const auto r =
      testing::run_mission(jobs, params(StrategyKind::closest, DispatchMode::managed, 4));
  std::ostringstream csv;
  write_completions_csv(csv, r.completions);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,job,robot,completed");
  std::size_t rows = 0;
  double last_t = -1.0;
  while (std::getline(in, line)) {
    ++rows;
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GE(t, last_t);
    last_t = t;
    EXPECT_EQ(line.substr(line.rfind(',') + 1), std::to_string(rows));
  }
  EXPECT_EQ(rows, jobs.size());
}

// Informational, no threshold: completion / lower bound per strategy with a crude congestion
// model; the mission benchmark measures this properly on the building.
void report_ratios(const std::vector<Job>& jobs, std::size_t robots) {
  for (bool congestion : {false, true}) {
    for (auto s : {StrategyKind::closest, StrategyKind::farthest, StrategyKind::clustering,
                   StrategyKind::partition}) {
      auto p = params(s, DispatchMode::managed, robots);
      p.congestion = congestion;
      const auto r = testing::run_mission(jobs, p);
      ASSERT_TRUE(r.all_done);
      std::printf("congestion=%d strategy=%-10s completion_s=%7.2f ratio=%.3f\n",
                  congestion ? 1 : 0, std::string(to_string(s)).c_str(), r.completion_s,
                  r.completion_s / bound(jobs, p));
    }
  }
}

TEST(Mission, ReportsRatiosWithAndWithoutCongestion) { report_ratios(rooms(), 12); }

// Slower (seconds): 100 robots on a 25 x 20 grid of 500 jobs. Run it with
// --gtest_also_run_disabled_tests --gtest_filter='*Ratios*'.
TEST(Mission, DISABLED_ReportsRatiosAt100Robots) {
  std::vector<Job> jobs;
  JobId id = 0;
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 25; ++x) jobs.push_back(job_at(id++, 2.0 + 3.0 * x, 2.0 + 3.0 * y));
  }
  report_ratios(jobs, 100);
}

}  // namespace
}  // namespace centibots::dispatch
