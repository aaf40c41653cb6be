// Our partition strategy's regions, their binding to robots, and the mission lower bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "centibots/dispatch/lower_bound.hpp"
#include "centibots/dispatch/partition_plan.hpp"
#include "centibots/dispatch/partition_routes.hpp"
#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;
const EuclideanTravelCost kEuclid;

// Two groups of five far apart: around (-20, 0) and (30, 0); start at the origin.
std::vector<Job> two_groups() {
  std::vector<Job> jobs;
  for (JobId i = 0; i < 5; ++i) jobs.push_back(job_at(i, -20.0 + i * 0.5, i * 0.3));
  for (JobId i = 5; i < 10; ++i) jobs.push_back(job_at(i, 30.0 + (i - 5) * 0.5, (i - 5) * 0.3));
  return jobs;
}

std::vector<Job> grid_jobs(int w, int h, double step_m) {
  std::vector<Job> jobs;
  JobId id = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) jobs.push_back(job_at(id++, x * step_m, y * step_m));
  }
  return jobs;
}

TEST(Partition, EveryJobInExactlyOneBalancedRegion) {
  const auto jobs = grid_jobs(7, 5, 2.0);  // 35 jobs
  PartitionParams by_count;
  by_count.balance_by_time = false;
  const auto clusters = partition_jobs(jobs, 4, {0, 0}, kEuclid, by_count);
  ASSERT_EQ(clusters.size(), 4U);
  std::multiset<JobId> seen;
  for (const auto& c : clusters) {
    EXPECT_LE(c.jobs.size(), (jobs.size() + 3) / 4);  // capacity ceil(n/k)
    EXPECT_TRUE(std::find(c.jobs.begin(), c.jobs.end(), c.medoid.id) != c.jobs.end());
    seen.insert(c.jobs.begin(), c.jobs.end());
  }
  EXPECT_EQ(seen.size(), jobs.size());
  for (const auto& j : jobs) EXPECT_EQ(seen.count(j.id), 1U);
}

TEST(Partition, SeparatedGroupsBecomeSeparateRegions) {
  const auto clusters = partition_jobs(two_groups(), 2, {0, 0}, kEuclid, {});
  ASSERT_EQ(clusters.size(), 2U);
  for (const auto& c : clusters) {
    const bool left = c.jobs.front() < 5;
    for (JobId id : c.jobs) EXPECT_EQ(id < 5, left) << "job " << id << " crosses regions";
  }
}

TEST(Partition, IsDeterministicAndClampsK) {
  const auto jobs = grid_jobs(4, 4, 1.0);
  const auto a = partition_jobs(jobs, 3, {0, 0}, kEuclid, {});
  const auto b = partition_jobs(jobs, 3, {0, 0}, kEuclid, {});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].jobs, b[i].jobs);
  EXPECT_EQ(partition_jobs(jobs, 100, {0, 0}, kEuclid, {}).size(), jobs.size());
  EXPECT_EQ(partition_jobs(jobs, 0, {0, 0}, kEuclid, {}).size(), 1U);
  EXPECT_TRUE(partition_jobs({}, 3, {0, 0}, kEuclid, {}).empty());
}

TEST(Partition, CancelStillReturnsACompletePartition) {
  const auto jobs = grid_jobs(6, 6, 1.0);
  PartitionParams p;
  p.cancel = [] { return true; };
  std::size_t total = 0;
  for (const auto& c : partition_jobs(jobs, 5, {0, 0}, kEuclid, p)) total += c.jobs.size();
  EXPECT_EQ(total, jobs.size());
}

TEST(PartitionPlan, FarRegionsAreBoundFirstThenShared) {
  PartitionPlan plan;
  plan.build(two_groups(), 2, {0, 0}, kEuclid, {});
  auto open = [](JobId) { return true; };
  // The right group (around x = 30) is farther from the start: the first robot gets it.
  const auto first = plan.home_jobs(1, open, kEuclid);
  ASSERT_FALSE(first.empty());
  EXPECT_GE(first.front(), 5U);
  const auto second = plan.home_jobs(2, open, kEuclid);
  ASSERT_FALSE(second.empty());
  EXPECT_LT(second.front(), 5U);
  // All regions owned: a third robot shares the one with more open jobs per owner.
  auto left_done = [](JobId id) { return id >= 5 || id == 0; };  // left region nearly done
  const auto third = plan.home_jobs(3, left_done, kEuclid);
  ASSERT_FALSE(third.empty());
  EXPECT_GE(third.front(), 5U);
  // A lost robot frees its region for a newcomer.
  plan.release(2);
  const auto fourth = plan.home_jobs(4, open, kEuclid);
  ASSERT_FALSE(fourth.empty());
  EXPECT_LT(fourth.front(), 5U);
}

TEST(PartitionPlan, LateJobsJoinTheNearestRegion) {
  PartitionPlan plan;
  plan.build(two_groups(), 2, {0, 0}, kEuclid, {});
  plan.add_job(job_at(42, -19, 1), kEuclid);
  auto open = [](JobId) { return true; };
  const auto right = plan.home_jobs(1, open, kEuclid);
  const auto left = plan.home_jobs(2, open, kEuclid);
  EXPECT_TRUE(std::find(left.begin(), left.end(), 42U) != left.end());
  EXPECT_TRUE(std::find(right.begin(), right.end(), 42U) == right.end());
}

// Jobs of the region nearer to the start minus jobs of the farther one (k = 2).
long near_minus_far(const std::vector<JobCluster>& c) {
  const bool first_near = c[0].medoid.position_m.x_m < c[1].medoid.position_m.x_m;
  const auto near = static_cast<long>(c[first_near ? 0 : 1].jobs.size());
  const auto far = static_cast<long>(c[first_near ? 1 : 0].jobs.size());
  return near - far;
}

TEST(Partition, RegionsAreBalancedByTimeNotCount) {
  // 40 jobs on a line away from the start: the far region costs its robot the drive there,
  // so balancing by time gives it fewer jobs than balancing by count does.
  std::vector<Job> jobs;
  for (JobId i = 0; i < 40; ++i) jobs.push_back(job_at(i, 1.0 + i, 0));
  const auto by_time = partition_jobs(jobs, 2, {0, 0}, kEuclid, {});
  PartitionParams count;
  count.balance_by_time = false;
  const auto by_count = partition_jobs(jobs, 2, {0, 0}, kEuclid, count);
  ASSERT_EQ(by_time.size(), 2U);
  ASSERT_EQ(by_count.size(), 2U);
  EXPECT_GT(near_minus_far(by_time), near_minus_far(by_count))
      << near_minus_far(by_time) << " vs " << near_minus_far(by_count);
  EXPECT_GT(near_minus_far(by_time), 0);
}

TEST(Partition, RegionJobsComeInTourOrderFromTheStart) {
  // Collinear jobs with shuffled ids: the best open path from the start sweeps outwards.
  const std::vector<Job> jobs{job_at(3, 4, 0), job_at(0, 2, 0), job_at(5, 6, 0),
                              job_at(1, 1, 0), job_at(4, 5, 0), job_at(2, 3, 0)};
  const auto clusters = partition_jobs(jobs, 1, {0, 0}, kEuclid, {});
  ASSERT_EQ(clusters.size(), 1U);
  EXPECT_EQ(clusters[0].jobs, (std::vector<JobId>{1, 0, 2, 3, 4, 5}));
}

TEST(PartitionPlan, OnlyJobsTheRobotReachesBeforeTheOwnerMayBeStolen) {
  PartitionPlan plan;
  plan.build(two_groups(), 2, {0, 0}, kEuclid, {});
  auto open = [](JobId) { return true; };
  plan.home_jobs(1, open, kEuclid);  // robot 1 owns the right group (x around 30)
  plan.home_jobs(2, open, kEuclid);  // robot 2 owns the left group
  Point2 owner_at{0, 0};
  auto where = [&](RobotId r) -> std::optional<PartitionPlan::OwnerState> {
    if (r != 1) return std::nullopt;
    return PartitionPlan::OwnerState{owner_at, 0.0};
  };
  const auto right = two_groups();
  // Robot 2 at (29, 0) is closer to the right group than its owner at the start.
  auto steal = plan.stealable(2, {29, 0}, right, where, kEuclid);
  EXPECT_EQ(steal.size(), 5U);
  for (JobId id : steal) EXPECT_GE(id, 5U);  // never its own jobs
  // The owner is at its region already: its next job stays with it; only the tail of its
  // tour, which the owner reaches later than the thief, may go.
  owner_at = {30.0, 0.0};
  steal = plan.stealable(2, {29, 0}, right, where, kEuclid);
  EXPECT_LT(steal.size(), 5U);
  EXPECT_TRUE(std::find(steal.begin(), steal.end(), 5U) == steal.end());
  // Far away from the region, a robot steals nothing from an owner already there.
  EXPECT_TRUE(plan.stealable(2, {-20, 0}, right, where, kEuclid).empty());
}

TEST(PartitionPlan, ASilentRobotGetsItsRegionBackWhenHeardAgain) {
  PartitionPlan plan;
  plan.build(two_groups(), 2, {0, 0}, kEuclid, {});
  auto open = [](JobId) { return true; };
  ASSERT_GE(plan.home_jobs(1, open, kEuclid).front(), 5U);  // the far (right) region
  ASSERT_LT(plan.home_jobs(2, open, kEuclid).front(), 5U);  // the left one
  // Both go silent (out of range, working on through the jobs they carry) ...
  plan.release(1);
  plan.release(2);
  // ... and robot 2 is heard first: it gets its own region back, not the farthest free one.
  EXPECT_LT(plan.home_jobs(2, open, kEuclid).front(), 5U);
  EXPECT_GE(plan.home_jobs(1, open, kEuclid).front(), 5U);
  // A region somebody took meanwhile is not given back: the returning robot shares by load.
  plan.release(2);
  EXPECT_LT(plan.home_jobs(3, open, kEuclid).front(), 5U);  // newcomer takes the free region
  EXPECT_FALSE(plan.home_jobs(2, open, kEuclid).empty());
}

TEST(PartitionPlan, ASilentOwnerIsPresumedAtWorkUntilItsReportIsOverdue) {
  PartitionPlan plan;
  plan.build(two_groups(), 2, {0, 0}, kEuclid, {});
  auto open = [](JobId) { return true; };
  plan.home_jobs(1, open, kEuclid);  // robot 1 owns the right group (x around 30)
  plan.home_jobs(2, open, kEuclid);
  double worked_m = 0.0;
  auto where = [&](RobotId r) -> std::optional<PartitionPlan::OwnerState> {
    if (r != 1) return std::nullopt;
    return PartitionPlan::OwnerState{{0.0, 0.0}, worked_m};  // last heard at the start
  };
  const auto jobs = two_groups();
  // Heard just now at the start: robot 2, already at the region, may take all of it.
  EXPECT_EQ(plan.stealable(2, {29, 0}, jobs, where, kEuclid, 20.0).size(), 5U);
  // Silent for a while: it has presumably driven there and done the first jobs of its tour,
  // which must not be done twice; only what it has not reached yet may go.
  worked_m = 35.0;
  const auto steal = plan.stealable(2, {29, 0}, jobs, where, kEuclid, 20.0);
  EXPECT_LT(steal.size(), 5U);
  for (JobId id : steal) EXPECT_NE(id, 5U);  // the tour's first job is presumably done
  // Silent for far longer than its tour and the drive back take: presumed dead, all free.
  worked_m = 30.0 + 5 * 5.0 + 35.0 + 20.0 + 1.0;
  EXPECT_EQ(plan.stealable(2, {29, 0}, jobs, where, kEuclid, 20.0).size(), 5U);
}

// --- route balancing ---------------------------------------------------------------------

std::vector<std::vector<std::size_t>> chunks(std::size_t n, std::size_t k) {
  std::vector<std::vector<std::size_t>> r(k);
  for (std::size_t i = 0; i < n; ++i) r[i * k / n].push_back(i);
  return r;
}

double longest_m(const std::vector<Job>& jobs, const std::vector<std::vector<std::size_t>>& routes,
                 double job_cost_m) {
  double m = 0.0;
  for (const auto& r : routes) m = std::max(m, route_cost_m(jobs, r, {0, 0}, kEuclid, job_cost_m));
  return m;
}

TEST(PartitionRoutes, TheLongestRouteGetsShorterAndNoJobIsLost) {
  // 30 jobs on a line away from the start, cut into three equal chunks: the far chunk costs
  // its robot the drive there on top of the same work, so it is the longest.
  std::vector<Job> jobs;
  for (JobId i = 0; i < 30; ++i) jobs.push_back(job_at(i, 1.0 + i, 0));
  const auto before = chunks(jobs.size(), 3);
  RouteBalanceParams p;
  p.job_cost_m = 5.0;
  const auto after = balance_routes(jobs, before, {0, 0}, kEuclid, p);
  ASSERT_EQ(after.size(), 3U);
  EXPECT_LT(longest_m(jobs, after, 5.0), longest_m(jobs, before, 5.0) - 1.0);
  std::multiset<std::size_t> seen;
  for (const auto& r : after) {
    EXPECT_FALSE(r.empty());
    seen.insert(r.begin(), r.end());
  }
  ASSERT_EQ(seen.size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(seen.count(i), 1U);
  // The route that reaches the farthest job does fewer jobs than the one nearest the start.
  auto route_of = [&](std::size_t job) {
    for (const auto& r : after)
      if (std::find(r.begin(), r.end(), job) != r.end()) return r.size();
    return std::size_t{0};
  };
  EXPECT_LT(route_of(29), route_of(0));
  // Deterministic.
  EXPECT_EQ(balance_routes(jobs, before, {0, 0}, kEuclid, p), after);
}

TEST(PartitionRoutes, BalancedRegionsAreNoLongerThanCompactOnes) {
  const auto jobs = grid_jobs(8, 6, 2.0);
  PartitionParams compact;
  compact.balance_routes = false;
  PartitionParams balanced;
  auto longest = [&](const std::vector<JobCluster>& clusters) {
    std::map<JobId, std::size_t> index;
    for (std::size_t i = 0; i < jobs.size(); ++i) index[jobs[i].id] = i;
    double m = 0.0;
    for (const auto& c : clusters) {
      std::vector<std::size_t> r;
      for (JobId id : c.jobs) r.push_back(index.at(id));
      m = std::max(m, route_cost_m(jobs, r, {0, 0}, kEuclid, balanced.job_cost_m));
    }
    return m;
  };
  const auto a = partition_jobs(jobs, 5, {0, 0}, kEuclid, compact);
  const auto b = partition_jobs(jobs, 5, {0, 0}, kEuclid, balanced);
  EXPECT_LE(longest(b), longest(a) + 1e-9);
  std::size_t total = 0;
  for (const auto& c : b) total += c.jobs.size();
  EXPECT_EQ(total, jobs.size());
}

/// Seeded jobs scattered over a 40 x 30 m floor (a plane: no walls), cut in k chunks by index.
std::vector<Job> scattered_jobs(std::size_t n, unsigned seed) {
  std::vector<Job> jobs;
  unsigned x = seed * 2654435761U + 1U;
  auto next = [&] { return (x = x * 1664525U + 1013904223U) >> 8; };
  for (JobId i = 0; i < n; ++i) {
    const double px = static_cast<double>(next() % 4000) / 100.0;
    const double py = static_cast<double>(next() % 3000) / 100.0;
    jobs.push_back(job_at(i, px, py));
  }
  return jobs;
}

void expect_every_job_once(const std::vector<std::vector<std::size_t>>& routes, std::size_t n) {
  std::multiset<std::size_t> seen;
  for (const auto& r : routes) {
    EXPECT_FALSE(r.empty());
    seen.insert(r.begin(), r.end());
  }
  ASSERT_EQ(seen.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen.count(i), 1U);
}

TEST(PartitionRoutes, KicksNeverLoseToTheDescentAndBeatItOnSomeInstances) {
  // The iterated local search keeps the descent's result unless it finds a lower makespan,
  // so it is never worse; on scattered instances the descent stops in local optima that a
  // kick gets out of (a search whose kicks did nothing would beat it on none).
  int better = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const auto jobs = scattered_jobs(40, seed);
    const auto start = chunks(jobs.size(), 6);
    RouteBalanceParams descent;
    descent.kicks = 0;
    RouteBalanceParams search;
    search.kicks = 200;
    const auto a = balance_routes(jobs, start, {0, 0}, kEuclid, descent);
    const auto b = balance_routes(jobs, start, {0, 0}, kEuclid, search);
    expect_every_job_once(b, jobs.size());
    const double ma = longest_m(jobs, a, descent.job_cost_m);
    const double mb = longest_m(jobs, b, search.job_cost_m);
    EXPECT_LE(mb, ma + 1e-9) << "seed " << seed;
    if (mb < ma - 1e-6) ++better;
    EXPECT_EQ(balance_routes(jobs, start, {0, 0}, kEuclid, search), b) << "not deterministic";
  }
  EXPECT_GT(better, 0);
}

TEST(PartitionRoutes, PostsStayOnePerRouteAndTheWalksToThemCount) {
  const auto jobs = scattered_jobs(36, 7);
  const auto start = chunks(jobs.size(), 6);
  // Posts on three job places (a post is a job's place; index 0 also a job of route 0).
  RoutePosts posts(6);
  posts[0] = 0;
  posts[2] = 17;
  posts[5] = 35;
  auto makespan = [&](const std::vector<std::vector<std::size_t>>& routes, const RoutePosts& q) {
    double m = 0.0;
    for (std::size_t r = 0; r < routes.size(); ++r)
      m = std::max(m, route_cost_m(jobs, routes[r], {0, 0}, kEuclid, 5.0, q[r]));
    return m;
  };
  const double before = makespan(start, posts);
  RoutePosts after_posts = posts;
  RouteBalanceParams p;
  const auto after = balance_routes(jobs, start, {0, 0}, kEuclid, p, &after_posts);
  expect_every_job_once(after, jobs.size());
  ASSERT_EQ(after_posts.size(), 6U);
  std::multiset<std::size_t> held;
  for (const auto& q : after_posts)
    if (q) held.insert(*q);
  EXPECT_EQ(held, (std::multiset<std::size_t>{0, 17, 35})) << "a post was lost or duplicated";
  EXPECT_LE(makespan(after, after_posts), before + 1e-9);
  // The walk counts: a route's cost with its post is its cost without plus the walk from its
  // last job to the post.
  for (std::size_t r = 0; r < after.size(); ++r) {
    if (!after_posts[r]) continue;
    const double walk = euclidean_m(jobs[after[r].back()].position_m, jobs[*after_posts[r]].position_m);
    EXPECT_NEAR(route_cost_m(jobs, after[r], {0, 0}, kEuclid, 5.0, after_posts[r]),
                route_cost_m(jobs, after[r], {0, 0}, kEuclid, 5.0) + walk, 1e-9);
  }
  // Deterministic, posts included.
  RoutePosts again = posts;
  EXPECT_EQ(balance_routes(jobs, start, {0, 0}, kEuclid, p, &again), after);
  EXPECT_EQ(again, after_posts);
}

TEST(PartitionRoutes, WithLinksEveryPostEndsARegionOnAJobPlaceAndNoneTwice) {
  // A long corridor of jobs from the start: far tours need relay chains back to it.
  std::vector<Job> jobs;
  for (JobId i = 0; i < 40; ++i) jobs.push_back(job_at(i, 2.0 + 2.0 * i, (i % 2) * 1.0));
  PartitionParams p;
  p.links.spacing_m = 12.0;
  p.links.max_walk_m = 30.0;
  const auto clusters = partition_jobs(jobs, 6, {0, 0}, kEuclid, p);
  std::set<JobId> posts;
  for (const auto& c : clusters) {
    if (!c.post) continue;
    EXPECT_FALSE(c.jobs.empty());
    EXPECT_TRUE(posts.insert(c.post->id).second) << "post " << c.post->id << " twice";
    EXPECT_TRUE(std::any_of(jobs.begin(), jobs.end(), [&](const Job& j) { return j == *c.post; }));
  }
  EXPECT_FALSE(posts.empty());
  PartitionParams off = p;
  off.links.spacing_m = 0.0;
  for (const auto& c : partition_jobs(jobs, 6, {0, 0}, kEuclid, off)) EXPECT_FALSE(c.post);
}

// --- lower bound ---------------------------------------------------------------------------

TEST(LowerBound, OneRobotOneJobIsTravelPlusRotation) {
  LowerBoundInput in;
  in.jobs = {job_at(0, 10, 0)};
  in.speed_mps = 2.0;
  in.rotation_s = 4.0;
  const auto lb = mission_lower_bound(in, kEuclid);
  ASSERT_TRUE(lb) << lb.error().message;
  EXPECT_DOUBLE_EQ(lb->farthest_job_s, 10.0 / 2.0 + 4.0);
  EXPECT_DOUBLE_EQ(lb->bound_s, lb->farthest_job_s);
}

TEST(LowerBound, IsTheLargerTermAndBelowAFeasibleSchedule) {
  LowerBoundInput in;
  in.jobs = grid_jobs(5, 4, 3.0);
  in.speed_mps = 1.0;
  in.rotation_s = 2.0;
  for (std::size_t robots : {1U, 2U, 5U, 50U}) {
    in.robots = robots;
    const auto lb = mission_lower_bound(in, kEuclid);
    ASSERT_TRUE(lb);
    EXPECT_DOUBLE_EQ(lb->bound_s, std::max(lb->farthest_job_s, lb->mst_share_s));
    // A feasible schedule: robot r does jobs r, r + k, ... in id order, from the start.
    double makespan = 0.0;
    for (std::size_t r = 0; r < robots; ++r) {
      Point2 at = in.start_m;
      double t = 0.0;
      for (std::size_t j = r; j < in.jobs.size(); j += robots) {
        t += euclidean_m(at, in.jobs[j].position_m) / in.speed_mps + in.rotation_s;
        at = in.jobs[j].position_m;
      }
      makespan = std::max(makespan, t);
    }
    EXPECT_LE(lb->bound_s, makespan + 1e-9) << robots << " robots";
  }
  // The MST of collinear points is their extent.
  in.jobs = {job_at(0, 1, 0), job_at(1, 4, 0), job_at(2, 2, 0)};
  in.robots = 1;
  EXPECT_DOUBLE_EQ(mission_lower_bound(in, kEuclid)->mst_m, 4.0);
}

TEST(LowerBound, BadInputHasATypedError) {
  LowerBoundInput in;
  in.jobs = {job_at(0, 1, 0)};
  in.robots = 0;
  EXPECT_EQ(mission_lower_bound(in, kEuclid).error().code, LowerBoundErrorCode::no_robots);
  in.robots = 1;
  in.speed_mps = 0.0;
  EXPECT_EQ(mission_lower_bound(in, kEuclid).error().code, LowerBoundErrorCode::bad_speed);
  in.speed_mps = 1.0;
  in.rotation_s = -1.0;
  EXPECT_EQ(mission_lower_bound(in, kEuclid).error().code, LowerBoundErrorCode::bad_rotation);
  in.jobs.clear();
  in.rotation_s = 1.0;
  EXPECT_DOUBLE_EQ(mission_lower_bound(in, kEuclid)->bound_s, 0.0);
}

}  // namespace
}  // namespace centibots::dispatch
