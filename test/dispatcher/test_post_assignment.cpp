// Protect stage (ours): the open guard posts planned onto the free robots all at once
// (post_assignment.hpp), checked against brute force, and handed out by the dispatcher.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>

#include "centibots/dispatch/post_assignment.hpp"
#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;
using testing::of_type;
using testing::request;
using testing::status;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Score {
  std::size_t matched = 0;
  double longest_m = 0.0;
  double sum_m = 0.0;
};

Score score(const std::vector<std::vector<double>>& c, const std::vector<std::optional<std::size_t>>& a) {
  Score s;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (!a[r]) continue;
    ++s.matched;
    s.longest_m = std::max(s.longest_m, c[r][*a[r]]);
    s.sum_m += c[r][*a[r]];
  }
  return s;
}

// Every partial one-to-one assignment over finite costs; the best by (most matched, least
// longest, least sum).
Score brute_force(const std::vector<std::vector<double>>& c) {
  const std::size_t rows = c.size();
  const std::size_t cols = c.front().size();
  Score best;
  bool any = false;
  std::vector<std::optional<std::size_t>> a(rows);
  std::vector<char> used(cols, 0);
  std::function<void(std::size_t)> rec = [&](std::size_t r) {
    if (r == rows) {
      const Score s = score(c, a);
      const bool better = !any || s.matched > best.matched ||
                          (s.matched == best.matched &&
                           (s.longest_m < best.longest_m || (s.longest_m == best.longest_m && s.sum_m < best.sum_m)));
      if (better) best = s;
      any = true;
      return;
    }
    a[r].reset();
    rec(r + 1);
    for (std::size_t j = 0; j < cols; ++j) {
      if (used[j] || !std::isfinite(c[r][j])) continue;
      used[j] = 1;
      a[r] = j;
      rec(r + 1);
      used[j] = 0;
      a[r].reset();
    }
  };
  rec(0);
  return best;
}

TEST(PostAssignment, MatchesBruteForceOnSmallRandomProblems) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t rows = 1 + rng() % 5;
    const std::size_t cols = 1 + rng() % 5;
    std::vector<std::vector<double>> c(rows, std::vector<double>(cols));
    for (auto& row : c)
      for (double& x : row) x = rng() % 6 == 0 ? kInf : static_cast<double>(rng() % 20);
    const auto a = bottleneck_assignment(c);
    ASSERT_EQ(a.size(), rows);
    std::vector<char> used(cols, 0);
    for (const auto& col : a) {
      if (!col) continue;
      ASSERT_LT(*col, cols);
      EXPECT_FALSE(used[*col]) << "a column given twice";
      used[*col] = 1;
    }
    const Score got = score(c, a);
    const Score want = brute_force(c);
    EXPECT_EQ(got.matched, want.matched);
    EXPECT_EQ(got.longest_m, want.longest_m);
    EXPECT_EQ(got.sum_m, want.sum_m);
  }
}

TEST(PostAssignment, TheFarPostGoesToTheRobotAlreadyOutThere) {
  // Posts at 5 m and 40 m along a corridor; robots at the start (0) and at 35 m: each takes
  // the post it is near, the longest drive is 5 m.
  const std::vector<Job> posts{job_at(1, 5, 0, JobKind::guard), job_at(2, 40, 0, JobKind::guard)};
  const std::vector<FreeRobot> robots{{10, {0, 0}}, {11, {35, 0}}};
  const auto plan = plan_posts(posts, robots, EuclideanTravelCost{});
  ASSERT_EQ(plan.size(), 2U);
  EXPECT_EQ(plan[0], (std::pair<RobotId, JobId>{10, 1}));
  EXPECT_EQ(plan[1], (std::pair<RobotId, JobId>{11, 2}));
}

TEST(PostAssignment, WithFewerRobotsThanPostsEachRobotGetsOneAndAnExcludedPairIsNotPlanned) {
  const std::vector<Job> posts{job_at(1, 5, 0, JobKind::guard), job_at(2, 10, 0, JobKind::guard),
                               job_at(3, 20, 0, JobKind::guard)};
  const std::vector<FreeRobot> robots{{10, {9, 0}}};
  auto plan = plan_posts(posts, robots, EuclideanTravelCost{});
  ASSERT_EQ(plan.size(), 1U);
  EXPECT_EQ(plan[0], (std::pair<RobotId, JobId>{10, 2}));
  plan = plan_posts(posts, robots, EuclideanTravelCost{},
                    [](RobotId robot, JobId job) { return robot == 10 && job == 2; });
  ASSERT_EQ(plan.size(), 1U);
  EXPECT_NE(plan[0].second, 2U);
}

DispatcherConfig protect_config() {
  DispatcherConfig c;
  c.strategy = StrategyKind::closest;
  c.nearby.enabled = false;
  c.protect.enabled = true;
  return c;
}

TEST(PostAssignment, TheFirstRequestOfTheStageAssignsEveryFreeRobotItsPlannedPost) {
  Dispatcher d(protect_config(), testing::euclid());
  // Three robots asked for work during the search; the search is over.
  d.add_jobs({job_at(50, 100, 100)});
  d.handle(request(1, 0, 0), 0.0);
  d.handle(JobDone{1, 50}, 1.0);
  d.handle(request(2, 1, 0), 1.0);
  d.handle(request(3, 38, 0), 1.0);
  d.handle(status(1, 0, 0), 9.5);
  d.handle(status(2, 1, 0), 9.5);
  d.handle(status(3, 38, 0), 9.5);
  // The protect stage: posts at 2 m and 40 m. Robot 1 at the start asks first; one request
  // at a time, robot 2 (at 1 m), asking next, could take the far post, 39 m away, with
  // robot 3 beside it. The plan gives the far post to robot 3 and the near one to robot 2.
  d.add_jobs({job_at(100, 2, 0, JobKind::guard), job_at(101, 40, 0, JobKind::guard)});
  const auto out = of_type<JobAssignment>(d.handle(request(1, 0, 0), 10.0));
  ASSERT_EQ(out.size(), 2U);
  std::map<RobotId, JobId> got;
  for (const auto& a : out) got[a.robot] = a.job.id;
  // Both plans drive 2 m at most; this one drives 3 m in all, the other (robot 1) 4 m.
  EXPECT_EQ(got, (std::map<RobotId, JobId>{{2, 100}, {3, 101}}));
  // The robot left over, the one that asked, gets no post.
  EXPECT_TRUE(of_type<JobAssignment>(d.handle(request(1, 0, 0), 10.5)).empty());
}

TEST(PostAssignment, AnOpenPostGoesToAFreeRobotAtTheNextTickWithoutAskingAndNotToARobotLongUnheard) {
  Dispatcher d(protect_config(), testing::euclid());
  d.handle(request(1, 0, 0), 0.0);  // no jobs yet: both become clients
  d.handle(request(2, 30, 0), 0.0);
  d.handle(status(1, 0, 0), 20.0);
  d.handle(status(2, 30, 0), 1.0);  // not heard since
  d.add_jobs({job_at(100, 29, 0, JobKind::guard)});
  const auto a = of_type<JobAssignment>(d.tick(20.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].robot, 1U);  // robot 2 is nearer, but may be out of reach by now
  EXPECT_EQ(a[0].job.id, 100U);
  EXPECT_TRUE(of_type<JobAssignment>(d.tick(20.1)).empty());  // assigned once
}

}  // namespace
}  // namespace centibots::dispatch
