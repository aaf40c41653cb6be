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

// ---- Who is free for a post (Dispatcher::plan_guard_posts, fit_for_a_post): robot 1 stands
// next to the post, robot 9 far from it; robot 1 is made unfit one way at a time and the post
// must go to robot 9 (the control case: to robot 1).

constexpr JobId kPost = 100;  ///< the guard post, at (10, 0)
constexpr RobotId kNear = 1;  ///< at (9, 0)
constexpr RobotId kFar = 9;   ///< at (-30, 0)

/// Robot 9 asked for work at 0 s (none yet: it is a client) and is heard idle at 9.5 s.
void far_robot_asks(Dispatcher& d) {
  d.handle(request(kFar, -30, 0), 0.0);
  d.handle(status(kFar, -30, 0), 9.5);
}

/// The post appears at `at_s`; the robots the plan gives it to at the next tick.
std::vector<RobotId> post_goes_to(Dispatcher& d, double at_s = 10.0) {
  d.add_jobs({job_at(kPost, 10, 0, JobKind::guard)});
  std::vector<RobotId> to;
  for (const auto& a : of_type<JobAssignment>(d.tick(at_s))) {
    if (a.job.id == kPost) to.push_back(a.robot);
  }
  return to;
}

TEST(PostPlanFilters, TheNearestFreeRobotGetsThePost) {
  Dispatcher d(protect_config(), testing::euclid());
  d.handle(request(kNear, 9, 0), 0.0);
  far_robot_asks(d);
  d.handle(status(kNear, 9, 0), 9.5);
  EXPECT_EQ(post_goes_to(d), std::vector<RobotId>{kNear});
}

TEST(PostPlanFilters, ARobotTooWeakForAPostIsNotPlanned) {
  Dispatcher d(protect_config(), testing::euclid());
  d.handle(request(kNear, 9, 0), 0.0);
  far_robot_asks(d);
  d.handle(status(kNear, 9, 0, protect_config().protect.replace_below_battery - 0.05), 9.5);
  EXPECT_EQ(post_goes_to(d), std::vector<RobotId>{kFar});
}

TEST(PostPlanFilters, ARobotThatNeverAskedUsForWorkIsNotPlanned) {
  // Its status is overheard (another team's robot): no offer to work for us.
  Dispatcher d(protect_config(), testing::euclid());
  far_robot_asks(d);
  d.handle(status(kNear, 9, 0), 9.5);
  EXPECT_EQ(post_goes_to(d), std::vector<RobotId>{kFar});
}

TEST(PostPlanFilters, ABusyRobotIsNotPlannedUnlessItIsTheOneAsking) {
  Dispatcher d(protect_config(), testing::euclid());
  d.handle(request(kNear, 9, 0), 0.0);
  far_robot_asks(d);
  d.handle(status(kNear, 9, 0, 1.0, TaskStatus::travelling), 9.5);
  EXPECT_EQ(post_goes_to(d), std::vector<RobotId>{kFar});

  // The same, but robot 1 asks for work when the post appears: its status is older news.
  Dispatcher asks(protect_config(), testing::euclid());
  asks.handle(request(kNear, 9, 0), 0.0);
  far_robot_asks(asks);
  asks.handle(status(kNear, 9, 0, 1.0, TaskStatus::travelling), 9.5);
  asks.add_jobs({job_at(kPost, 10, 0, JobKind::guard)});
  const auto a = of_type<JobAssignment>(asks.handle(request(kNear, 9, 0), 10.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].robot, kNear);
  EXPECT_EQ(a[0].job.id, kPost);
}

TEST(PostPlanFilters, ARobotNeverLocatedIsNotPlanned) {
  Dispatcher d(protect_config(), testing::euclid());
  JobRequest blind = request(kNear, 9, 0);
  blind.position_m.reset();  // and no status: where it is, nobody knows
  d.handle(blind, 9.5);
  far_robot_asks(d);
  EXPECT_EQ(post_goes_to(d), std::vector<RobotId>{kFar});
}

TEST(PostPlanFilters, ARobotHoldingAJobIsNotPlanned) {
  Dispatcher d(protect_config(), testing::euclid());
  d.add_jobs({job_at(50, 9, 0)});
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(kNear, 9, 0), 0.0)).size(), 1U);  // job 50
  far_robot_asks(d);
  // Idle on its job (it has just arrived; its JobDone is on the way).
  RobotStatus s = status(kNear, 9, 0);
  s.current_job = 50;
  d.handle(s, 9.5);
  EXPECT_EQ(post_goes_to(d), std::vector<RobotId>{kFar});
}

TEST(PostPlanFilters, AGuardOnAnotherPostIsNotPlanned) {
  Dispatcher d(protect_config(), testing::euclid());
  d.add_jobs({job_at(60, 9, 0, JobKind::guard)});
  const auto first = of_type<JobAssignment>(d.handle(request(kNear, 9, 0), 0.0));
  ASSERT_EQ(first.size(), 1U);
  ASSERT_EQ(first[0].job.id, 60U);
  d.handle(JobDone{kNear, 60}, 1.0);
  ASSERT_TRUE(d.guards().is_guarding(kNear));
  far_robot_asks(d);
  d.handle(status(kNear, 9, 0), 9.5);  // idle on its post: it holds no job, it guards
  EXPECT_EQ(post_goes_to(d), std::vector<RobotId>{kFar});
}

TEST(PostPlanFilters, ARobotGivenUpOnIsNotPlannedThoughHeardWithinThePlansWindow) {
  // Heard within plan_heard_within_s, but silent for longer than requeue_after_s: the same
  // tick's re-queue marks it lost first.
  DispatcherConfig c = protect_config();
  c.requeue_after_s = 30.0;
  c.protect.plan_heard_within_s = 100.0;
  Dispatcher d(c, testing::euclid());
  d.handle(request(kNear, 9, 0), 0.0);
  d.handle(request(kFar, -30, 0), 0.0);
  d.handle(status(kFar, -30, 0), 35.0);
  EXPECT_EQ(post_goes_to(d, 40.0), std::vector<RobotId>{kFar});
  EXPECT_TRUE(d.robots().find(kNear)->lost);
}

/// Partition, managed: robot 1 at x = `near_x` does a job there, is given the guard post at
/// (10, 0) and gives it back (it could not get there) at 3 s; robot 9 at (15, 0) is a free
/// client. What robot 1's next request, at 4 s, brings.
std::vector<Outgoing> asks_again_after_giving_the_post_back(Dispatcher& d, double near_x) {
  d.add_jobs({job_at(50, near_x, 0)});
  EXPECT_EQ(of_type<JobAssignment>(d.handle(request(kNear, near_x, 0), 0.0)).size(), 1U);  // job 50
  d.handle(request(kFar, 15, 0), 0.0);
  d.handle(JobDone{kNear, 50}, 1.0);
  d.add_jobs({job_at(kPost, 10, 0, JobKind::guard)});
  const auto taken = of_type<JobAssignment>(d.handle(request(kNear, near_x, 0), 2.0));
  EXPECT_EQ(taken.size(), 1U);
  if (taken.empty() || taken[0].robot != kNear || taken[0].job.id != kPost) ADD_FAILURE() << "post not given";
  d.handle(JobAbandoned{kNear, kPost}, 3.0);
  EXPECT_TRUE(d.jobs().is_open(kPost));
  d.handle(status(kFar, 15, 0), 3.5);
  return d.handle(request(kNear, near_x, 0), 4.0);
}

DispatcherConfig partition_protect_config() {
  DispatcherConfig c = protect_config();
  c.mode = DispatchMode::managed;
  c.strategy = StrategyKind::partition;
  return c;
}

TEST(PostPlanFilters, APostGivenBackIsNotPlannedForTheSameRobotAgainForAWhile) {
  // A job given back is not offered to its robot again for requeue_after_s (Dispatcher::
  // gave_up_recently), and a post is not planned for it either. Robot 1 is 4 m from the
  // post, robot 9 5 m: nearer, but not twice as near (the next test: much nearer).
  Dispatcher d(partition_protect_config(), testing::euclid());
  const auto out = asks_again_after_giving_the_post_back(d, 6.0);
  const auto again = of_type<JobAssignment>(out);
  ASSERT_EQ(again.size(), 1U);
  EXPECT_EQ(again[0].robot, kFar);
  EXPECT_EQ(again[0].job.id, kPost);
  EXPECT_EQ(of_type<NoJob>(out).size(), 1U);  // robot 1: nothing else to do
}

TEST(PostPlanFilters, APostGivenBackIsNotTakenBackFromTheRobotItWentTo) {
  // Robot 1 (1 m from the post) is more than twice as near as robot 9 (5 m), which the post
  // went to: a held job a robot reaches in under half its holder's travel is taken over
  // (Dispatcher::overtakeable), not one this robot gave back a moment ago.
  Dispatcher d(partition_protect_config(), testing::euclid());
  const auto out = asks_again_after_giving_the_post_back(d, 9.0);
  for (const auto& a : of_type<JobAssignment>(out)) EXPECT_NE(a.robot, kNear) << "job " << a.job.id;
  EXPECT_TRUE(of_type<JobRevoked>(out).empty());
  EXPECT_EQ(d.jobs().holder(kPost), std::optional<RobotId>{kFar});
}

// ---- Auction mode: the posts are pushed too (plan_guard_posts from tick), no round needed.

DispatcherConfig auction_protect_config() {
  DispatcherConfig c = protect_config();
  c.mode = DispatchMode::auction;
  c.auction.timeout_s = 2.0;
  return c;
}

TEST(PostPlanAuction, OpenPostsArePushedToIdleClientsAtTheTickWithoutARound) {
  Dispatcher d(auction_protect_config(), testing::euclid());
  // Two robots asked for work during the search (no job left: they are clients).
  EXPECT_EQ(of_type<NoJob>(d.handle(OpenJobsQuery{1}, 0.0)).size(), 1U);
  EXPECT_EQ(of_type<NoJob>(d.handle(OpenJobsQuery{2}, 0.0)).size(), 1U);
  d.handle(status(1, 1, 0), 9.5);
  d.handle(status(2, 38, 0), 9.5);
  d.add_jobs({job_at(100, 2, 0, JobKind::guard), job_at(101, 40, 0, JobKind::guard)});
  std::map<RobotId, JobId> got;
  for (const auto& a : of_type<JobAssignment>(d.tick(10.0))) got[a.robot] = a.job.id;
  EXPECT_EQ(got, (std::map<RobotId, JobId>{{1, 100}, {2, 101}}));  // each the post it is near
  EXPECT_FALSE(d.open_round());
  EXPECT_EQ(d.stats().rounds_opened, 0U);
}

TEST(PostPlanAuction, APostOfferedInARoundIsPushedAtTheTickAndTheBidGetsItAgain) {
  // A robot that queries while a post is open is offered it in a round (auction mode's
  // answer to a query); the next tick plans the post for it at once, and when its bid
  // closes the round it is sent the post it holds again, not a NoJob.
  Dispatcher d(auction_protect_config(), testing::euclid());
  d.handle(status(3, 4, 0), 9.5);
  d.add_jobs({job_at(102, 5, 0, JobKind::guard)});
  const auto offers = of_type<OpenJobsOffer>(d.handle(OpenJobsQuery{3}, 10.0));
  ASSERT_EQ(offers.size(), 1U);
  ASSERT_EQ(offers[0].jobs.size(), 1U);
  EXPECT_EQ(offers[0].jobs[0].id, 102U);
  const auto pushed = of_type<JobAssignment>(d.tick(10.1));
  ASSERT_EQ(pushed.size(), 1U);
  EXPECT_EQ(pushed[0].robot, 3U);
  EXPECT_EQ(pushed[0].job.id, 102U);
  ASSERT_TRUE(d.open_round());
  const auto closed = d.handle(Bid{3, offers[0].round, {102}}, 10.2);
  EXPECT_FALSE(d.open_round());
  const auto resent = of_type<JobAssignment>(closed);
  ASSERT_EQ(resent.size(), 1U);
  EXPECT_EQ(resent[0].job.id, 102U);
  EXPECT_TRUE(of_type<NoJob>(closed).empty());
  EXPECT_EQ(d.jobs().holder(102), 3U);
  EXPECT_EQ(d.stats().assignments, 1U);  // pushed once, re-sent after the round
}

}  // namespace
}  // namespace centibots::dispatch
