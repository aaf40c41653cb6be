// Managed mode, auction-as-managed, completions, re-queue on silence, nearby claims.
#include <gtest/gtest.h>

#include <set>

#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;
using testing::of_type;
using testing::request;
using testing::status;

DispatcherConfig managed(StrategyKind s = StrategyKind::closest) {
  DispatcherConfig c;
  c.mode = DispatchMode::managed;
  c.strategy = s;
  c.requeue_after_s = 30.0;
  c.nearby.enabled = false;
  return c;
}

Dispatcher with_line_jobs(DispatcherConfig c) {
  Dispatcher d(std::move(c), testing::euclid());
  d.add_jobs({job_at(1, 1, 0), job_at(2, 5, 0), job_at(3, 10, 0), job_at(4, 0, 3)});
  return d;
}

std::optional<JobId> assigned(const std::vector<Outgoing>& out) {
  const auto a = of_type<JobAssignment>(out);
  if (a.empty()) return std::nullopt;
  return a.front().job.id;
}

TEST(Managed, AssignsOneJobByTheStrategy) {
  Dispatcher d = with_line_jobs(managed(StrategyKind::closest));
  EXPECT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 1U);
  EXPECT_EQ(assigned(d.handle(request(2, 0, 0), 0.0)), 4U);  // job 1 is taken
  EXPECT_EQ(d.jobs().holder(1), 1U);
  EXPECT_EQ(d.stats().assignments, 2U);
}

TEST(Managed, ClusteringGoesFarFirstThenClose) {
  Dispatcher d = with_line_jobs(managed(StrategyKind::clustering));
  EXPECT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 3U);
  d.handle(JobDone{1, 3}, 20.0);
  // The dispatcher counted the completion: the next job is a follow-on, the closest to (10,0).
  EXPECT_EQ(assigned(d.handle(request(1, 10, 0), 20.0)), 2U);
}

TEST(Managed, AskingWhileHoldingResendsTheSameJob) {
  Dispatcher d = with_line_jobs(managed());
  EXPECT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 1U);
  EXPECT_EQ(assigned(d.handle(request(1, 0, 0), 1.0)), 1U);  // the reply was lost: same job
  EXPECT_EQ(d.stats().assignments, 1U);
  EXPECT_EQ(d.jobs().count(JobState::assigned), 1U);
}

TEST(Managed, EmptyQueueSaysSo) {
  Dispatcher d(managed(), testing::euclid());
  const auto no = of_type<NoJob>(d.handle(request(1, 0, 0), 0.0));
  ASSERT_EQ(no.size(), 1U);
  EXPECT_EQ(no[0].reason, NoJobReason::queue_empty);
}

TEST(Managed, AuctionAsManagedRanksFromTheOverheardStatus) {
  DispatcherConfig c = managed(StrategyKind::closest);
  c.mode = DispatchMode::auction_as_managed;
  Dispatcher d = with_line_jobs(c);
  d.handle(status(1, 10, 0), 0.0);
  JobRequest tiny;  // no position: the dispatcher knows it already
  tiny.robot = 1;
  EXPECT_EQ(assigned(d.handle(tiny, 0.5)), 3U);
  EXPECT_EQ(d.overheard_preference(1, 0.5).position_m, (Point2{10, 0}));
}

TEST(Requeue, JobsOfASilentRobotGoBackInTheQueue) {
  Dispatcher d = with_line_jobs(managed());
  EXPECT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 1U);
  d.handle(status(2, 50, 50), 0.0);
  for (double t = 1.0; t <= 30.0; t += 1.0) {
    EXPECT_TRUE(of_type<JobRevoked>(d.tick(t)).empty()) << t;
    d.handle(status(2, 50, 50), t);  // robot 2 keeps talking; robot 1 is silent
  }
  const auto revoked = of_type<JobRevoked>(d.tick(30.5));
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 1U);
  EXPECT_EQ(revoked[0].job, 1U);
  EXPECT_EQ(d.jobs().state(1), JobState::open);
  EXPECT_TRUE(d.robots().find(1)->lost);
  EXPECT_FALSE(d.robots().find(2)->lost);
  EXPECT_EQ(d.stats().requeued_jobs, 1U);
  EXPECT_TRUE(d.tick(31.0).empty());                          // re-queued once
  EXPECT_EQ(assigned(d.handle(request(3, 0, 0), 31.0)), 1U);  // someone else takes it
}

TEST(Requeue, ARobotBackOnItsRequeuedJobGetsItBack) {
  Dispatcher d = with_line_jobs(managed());
  d.handle(request(1, 0, 0), 0.0);
  d.tick(40.0);
  ASSERT_EQ(d.jobs().state(1), JobState::open);
  RobotStatus back = status(1, 0.5, 0, 0.9, TaskStatus::travelling);
  back.current_job = 1;
  EXPECT_TRUE(d.handle(back, 41.0).empty());
  EXPECT_EQ(d.jobs().holder(1), 1U);
}

TEST(Completion, RecordedOnceAndDuplicatesCounted) {
  Dispatcher d = with_line_jobs(managed());
  d.handle(request(1, 0, 0), 0.0);
  d.handle(JobDone{1, 1}, 12.0);
  const auto ack = d.handle(JobDone{1, 1}, 13.0);  // reported again: acknowledged
  ASSERT_EQ(ack.size(), 1U);
  ASSERT_TRUE(std::holds_alternative<ClaimAccepted>(ack[0]));
  EXPECT_EQ(std::get<ClaimAccepted>(ack[0]).robot, 1U);
  d.handle(JobDone{2, 1}, 14.0);   // another robot also did it
  d.handle(JobDone{2, 77}, 15.0);  // not ours
  ASSERT_EQ(d.jobs().completions().size(), 1U);
  EXPECT_EQ(d.jobs().completions()[0].job, 1U);
  EXPECT_EQ(d.jobs().completions()[0].robot, 1U);
  EXPECT_DOUBLE_EQ(d.jobs().completions()[0].time_s, 12.0);
  EXPECT_EQ(d.stats().duplicate_completions, 1U);
  EXPECT_EQ(d.stats().repeated_reports, 1U);
  EXPECT_EQ(d.stats().unknown_completions, 1U);
}

TEST(Completion, RecordsAreInTimeOrderForPlots) {
  Dispatcher d = with_line_jobs(managed());
  double t = 0.0;
  for (RobotId r = 1; r <= 4; ++r) {
    const auto job = assigned(d.handle(request(r, 0, 0), t));
    ASSERT_TRUE(job);
    t += 3.0;
    d.handle(JobDone{r, *job}, t);
  }
  const auto& rec = d.jobs().completions();
  ASSERT_EQ(rec.size(), 4U);
  for (std::size_t i = 1; i < rec.size(); ++i) EXPECT_LE(rec[i - 1].time_s, rec[i].time_s);
  EXPECT_TRUE(d.finished());
}

TEST(Completion, DoneByAnotherRobotRevokesTheHolder) {
  Dispatcher d = with_line_jobs(managed());
  d.handle(request(1, 0, 0), 0.0);  // robot 1 holds job 1
  const auto revoked = of_type<JobRevoked>(d.handle(JobDone{2, 1}, 5.0));
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 1U);
}

TEST(Nearby, AssignmentsCarryNearbyJobsAndClaimsNeedNoRoundTrip) {
  DispatcherConfig c = managed();
  c.nearby.enabled = true;
  c.nearby.radius_m = 4.5;
  Dispatcher d = with_line_jobs(c);
  const auto a = of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0));
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0].nearby_open.size(), 2U);  // jobs 4 (3.2 m) and 2 (4 m) from job 1
  EXPECT_EQ(a[0].nearby_open[0].id, 4U);
  d.handle(JobDone{1, 1}, 5.0);
  // The robot claims a nearby job on its own (e.g. out of radio range), and tells later.
  const auto pick =
      pick_nearby_job({1, 0}, a[0].nearby_open, c.nearby.radius_m, EuclideanTravelCost{});
  ASSERT_TRUE(pick);
  EXPECT_EQ(of_type<ClaimAccepted>(d.handle(JobClaim{1, pick->job}, 9.0)).size(), 1U);
  EXPECT_EQ(d.jobs().holder(pick->job), 1U);
  const auto taken = of_type<ClaimRejected>(d.handle(JobClaim{2, pick->job}, 9.5));
  ASSERT_EQ(taken.size(), 1U);
  EXPECT_EQ(taken[0].reason, ClaimRejectReason::taken);
  EXPECT_EQ(taken[0].holder, 1U);
  EXPECT_EQ(of_type<ClaimRejected>(d.handle(JobClaim{2, 1}, 9.6))[0].reason,
            ClaimRejectReason::already_done);
  EXPECT_EQ(of_type<ClaimRejected>(d.handle(JobClaim{2, 99}, 9.7))[0].reason,
            ClaimRejectReason::unknown_job);
}

TEST(Abandon, TheJobGoesBackInTheQueue) {
  Dispatcher d = with_line_jobs(managed());
  d.handle(request(1, 0, 0), 0.0);
  d.handle(JobAbandoned{2, 1}, 1.0);  // not the holder: ignored
  EXPECT_EQ(d.jobs().holder(1), 1U);
  d.handle(JobAbandoned{1, 1}, 2.0);
  EXPECT_EQ(d.jobs().state(1), JobState::open);
  EXPECT_EQ(d.stats().abandoned_jobs, 1U);
}

TEST(Partition, AHeldJobOfAStuckRobotGoesToAMuchCloserOne) {
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.regions = 2;
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(0, -20, 0), job_at(1, -19, 0), job_at(5, 30, 0)});
  EXPECT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 5U);  // far region bound first
  EXPECT_EQ(assigned(d.handle(request(2, 0, 0), 0.0)), 1U);  // its tour starts near the start
  d.handle(JobDone{2, 1}, 20.0);
  EXPECT_EQ(assigned(d.handle(request(2, -19, 0), 20.0)), 0U);
  d.handle(JobDone{2, 0}, 22.0);
  d.handle(status(1, 0.5, 0, 1.0, TaskStatus::travelling), 60.0);  // robot 1 stuck at start
  const auto out = d.handle(request(2, 28, 0), 60.0);
  EXPECT_EQ(assigned(out), 5U);
  const auto revoked = of_type<JobRevoked>(out);
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 1U);
  EXPECT_EQ(d.jobs().holder(5), 2U);
  EXPECT_EQ(d.stats().reassigned_jobs, 1U);
}

TEST(Reclaim, AHeldJobItsHeardHolderNoLongerNamesGoesBackInTheQueue) {
  Dispatcher d = with_line_jobs(managed());
  const auto held = assigned(d.handle(request(1, 0, 0), 0.0));
  ASSERT_TRUE(held.has_value());
  const JobId job = *held;
  // The holder says it is on the job: nothing happens however long that lasts.
  for (double t = 1.0; t < 60.0; t += 1.0) {
    RobotStatus on = status(1, 0, 0, 1.0, TaskStatus::travelling);
    on.current_job = job;
    EXPECT_TRUE(of_type<JobRevoked>(d.handle(on, t)).empty());
  }
  EXPECT_EQ(d.jobs().holder(job), 1U);
  // Then it is heard idle, naming no job (its JobAbandoned was lost): reopened after the
  // configured while, not at the first such status (that one may predate the assignment).
  const double wait = managed().reclaim_unclaimed_after_s;
  EXPECT_TRUE(of_type<JobRevoked>(d.handle(status(1, 0, 0), 60.0)).empty());
  EXPECT_TRUE(of_type<JobRevoked>(d.handle(status(1, 0, 0), 60.0 + wait / 2)).empty());
  const auto revoked = of_type<JobRevoked>(d.handle(status(1, 0, 0), 60.0 + wait));
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].job, job);
  EXPECT_EQ(d.jobs().state(job), JobState::open);
  EXPECT_EQ(d.stats().reclaimed_jobs, 1U);
}

TEST(Reclaim, TheWaitStartsAgainForEachNewHolder) {
  // Robot 1 holds job 1, and a status of its omits it; then robot 1 gives the job back. When
  // robot 2 gets the job later, its first status predates the assignment, as any first status
  // may: that starts robot 2's own wait, not robot 1's old one (a 100-robot run, 2026-12-17,
  // lost jobs a few seconds after each assignment this way, 18-47 assignments per job).
  Dispatcher d(managed(), testing::euclid());
  d.add_jobs({job_at(1, 1, 0)});
  ASSERT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 1U);
  d.handle(status(1, 0, 0), 1.0);
  d.handle(JobAbandoned{1, 1}, 2.0);
  ASSERT_EQ(assigned(d.handle(request(2, 0, 0), 30.0)), 1U);
  const double wait = managed().reclaim_unclaimed_after_s;
  EXPECT_TRUE(of_type<JobRevoked>(d.handle(status(2, 0, 0), 30.5)).empty());
  EXPECT_TRUE(of_type<JobRevoked>(d.handle(status(2, 0, 0), 30.5 + wait / 2)).empty());
  EXPECT_EQ(d.jobs().holder(1), 2U);
  const auto revoked = of_type<JobRevoked>(d.handle(status(2, 0, 0), 30.5 + wait));
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].reason, RevokeReason::disowned);
}

TEST(Reclaim, AReminderToARobotOnSomebodyElsesJobIsNotARequeue) {
  // Robot 1 still works on job 1 after the job went to robot 2 (its JobRevoked was lost):
  // the dispatcher tells it again, and the job stays robot 2's.
  Dispatcher d(managed(), testing::euclid());
  d.add_jobs({job_at(1, 1, 0)});
  ASSERT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 1U);
  d.handle(JobAbandoned{1, 1}, 1.0);
  ASSERT_EQ(assigned(d.handle(request(2, 0, 0), 2.0)), 1U);
  RobotStatus stale = status(1, 0, 0, 1.0, TaskStatus::travelling);
  stale.current_job = 1;
  const auto revoked = of_type<JobRevoked>(d.handle(stale, 3.0));
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 1U);
  EXPECT_EQ(revoked[0].reason, RevokeReason::reminder);
  EXPECT_EQ(d.jobs().holder(1), 2U);
}

TEST(Partition, AGuardOwnsNoJobOfItsRegion) {
  // Regions {1, 2}, {5}, {8}. Robot 1 guards post 1, a metre from post 2 of its own region;
  // robot 3 has finished its region and is far from post 2. A guard never leaves its post,
  // so post 2 must go to robot 3 rather than wait for its owner.
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.regions = 3;
  c.protect.enabled = true;
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(1, 30, 0, JobKind::guard), job_at(2, 31, 0, JobKind::guard), job_at(5, -30, 0, JobKind::guard),
              job_at(8, 0, 20)});
  EXPECT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 1U);
  EXPECT_EQ(assigned(d.handle(request(2, 0, 0), 0.0)), 5U);
  EXPECT_EQ(assigned(d.handle(request(3, 0, 0), 0.0)), 8U);
  d.handle(JobDone{1, 1}, 60.0);
  d.handle(status(1, 30, 0, 1.0, TaskStatus::working), 60.0);
  ASSERT_TRUE(d.guards().is_guarding(1));
  d.handle(JobDone{3, 8}, 61.0);
  EXPECT_EQ(assigned(d.handle(request(3, 0, 20), 61.0)), 2U);
}

TEST(HandOver, ReleaseGivesEveryUnfinishedJobAndAddIgnoresKnownIds) {
  Dispatcher d = with_line_jobs(managed());
  d.handle(request(1, 0, 0), 0.0);
  d.handle(JobDone{1, 1}, 3.0);
  d.handle(request(1, 0, 0), 3.0);  // holds job 4
  const auto released = d.release_unfinished();
  EXPECT_EQ(released.size(), 3U);  // 2, 3 open and 4 held
  EXPECT_TRUE(d.finished());
  EXPECT_EQ(of_type<NoJob>(d.handle(request(2, 0, 0), 4.0)).size(), 1U);
  DispatcherConfig other = managed();
  other.team = 7;
  Dispatcher e(other, testing::euclid());
  EXPECT_EQ(e.add_jobs(released), 3U);
  EXPECT_EQ(e.add_jobs(released), 0U);
  EXPECT_EQ(e.jobs().find(2)->team, 7U);
}

}  // namespace
}  // namespace centibots::dispatch

namespace centibots::dispatch {
namespace {

TEST(PartitionAhead, AnAssignmentCarriesTheNextJobsOfTheRobotsRegion) {
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.regions = 1;  // one region: every job is robot 1's
  c.partition.ahead_jobs = 2;
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(1, 1, 0), job_at(2, 2, 0), job_at(3, 3, 0), job_at(4, 4, 0)});
  const auto a = of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0));
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0].ahead.size(), 2U);  // capped at ahead_jobs
  for (const auto& j : a[0].ahead) EXPECT_NE(j.id, a[0].job.id);
  // The ahead jobs are still open: the robot claims each as it starts it.
  for (const auto& j : a[0].ahead) EXPECT_TRUE(d.jobs().is_open(j.id));
  const auto claimed = d.handle(JobClaim{1, a[0].ahead[0].id}, 1.0);
  EXPECT_EQ(of_type<ClaimRejected>(claimed).size(), 0U);
  EXPECT_EQ(d.jobs().holder(a[0].ahead[0].id), 1U);
}

TEST(PartitionExpect, TheFirstRequestPlansARegionForEveryExpectedRobot) {
  // Robots ask one after the other: without the commander's count the first plan is for the
  // one robot that asked; with it, for the whole team, and later requests keep that plan.
  const auto twelve = [] {
    std::vector<Job> jobs;
    for (JobId id = 0; id < 12; ++id) jobs.push_back(job_at(id, 2.0 + 3.0 * id, (id % 3) * 4.0));
    return jobs;
  };
  Dispatcher alone(managed(StrategyKind::partition), testing::euclid());
  alone.add_jobs(twelve());
  alone.handle(request(1, 0, 0), 0.0);
  EXPECT_EQ(alone.partition().clusters().size(), 1U);

  Dispatcher team(managed(StrategyKind::partition), testing::euclid());
  team.expect_robots(4);
  team.add_jobs(twelve());
  const auto first = of_type<JobAssignment>(team.handle(request(1, 0, 0), 0.0));
  ASSERT_EQ(first.size(), 1U);
  ASSERT_EQ(team.partition().clusters().size(), 4U);
  const auto plan = team.partition().clusters();
  std::set<JobId> given{first[0].job.id};
  for (RobotId r = 2; r <= 4; ++r) {
    const auto a = of_type<JobAssignment>(team.handle(request(r, 0, 0), 0.1 * r));
    ASSERT_EQ(a.size(), 1U);
    EXPECT_TRUE(given.insert(a[0].job.id).second);  // four robots, four different jobs
  }
  ASSERT_EQ(team.partition().clusters().size(), 4U);  // not re-planned
  for (std::size_t c = 0; c < plan.size(); ++c) EXPECT_EQ(team.partition().clusters()[c].jobs, plan[c].jobs);
  // A fifth robot (a fallback from another team) still grows the plan.
  team.handle(request(5, 0, 0), 10.0);
  EXPECT_EQ(team.partition().clusters().size(), 5U);
}

TEST(PartitionAhead, ByDefaultAWholeTenJobRegionRidesAlong) {
  // Out of radio range a robot can only work the jobs it carries: the rest of its region
  // would wait for it to come back in range and cost it a second trip out.
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.regions = 1;
  Dispatcher d(c, testing::euclid());
  std::vector<Job> jobs;
  for (JobId i = 1; i <= 10; ++i) jobs.push_back(job_at(i, static_cast<double>(i), 0));
  d.add_jobs(jobs);
  const auto a = of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].ahead.size(), 9U);
}

TEST(PartitionAhead, OtherStrategiesAndZeroSendNone) {
  Dispatcher closest = with_line_jobs(managed(StrategyKind::closest));
  EXPECT_TRUE(of_type<JobAssignment>(closest.handle(request(1, 0, 0), 0.0))[0].ahead.empty());
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.ahead_jobs = 0;
  Dispatcher off = with_line_jobs(c);
  EXPECT_TRUE(of_type<JobAssignment>(off.handle(request(1, 0, 0), 0.0))[0].ahead.empty());
}

TEST(PartitionNearby, JobsOfAnotherRegionDoNotRideAlong) {
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.regions = 2;
  c.partition.ahead_jobs = 0;
  c.nearby.enabled = true;
  c.nearby.radius_m = 6.0;
  Dispatcher d(c, testing::euclid());
  // Two groups 4 m apart: each group's jobs are within the nearby radius of the other's.
  d.add_jobs({job_at(1, -10, 0), job_at(2, -9.5, 0), job_at(3, -9, 0), job_at(4, -5, 0),
              job_at(5, -4.5, 0), job_at(6, -4, 0)});
  const auto a = of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0));
  ASSERT_EQ(a.size(), 1U);
  ASSERT_FALSE(a[0].nearby_open.empty());
  const auto region = d.partition().region_of(a[0].job.id);
  for (const auto& j : a[0].nearby_open) {
    EXPECT_EQ(d.partition().region_of(j.id), region) << "job " << j.id << " is another region's";
  }
}

std::vector<Job> grid_of(int w, int h) {
  std::vector<Job> jobs;
  JobId id = 1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) jobs.push_back(job_at(id++, 2.0 + 3.0 * x, 3.0 * y));
  return jobs;
}

TEST(PartitionRebuild, HeldJobsStayInTheRegionsAndTheirRobotsGetTheNewNextJobs) {
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.ahead_jobs = 3;
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(1, -20, 0), job_at(2, -21, 0), job_at(3, -22, 0), job_at(4, -23, 0),
              job_at(5, 30, 0), job_at(6, 31, 0), job_at(7, 32, 0), job_at(8, 33, 0)});
  // One robot asks: one region. A second: the plan is rebuilt with two, while robot 1 is on
  // its way to a job of the first plan.
  const auto first = of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0));
  ASSERT_EQ(first.size(), 1U);
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(2, 0, 0), 0.0)).size(), 1U);
  ASSERT_EQ(d.partition().clusters().size(), 2U);
  // Every unfinished job has a region, the held ones too (else nobody's, done last).
  for (JobId id = 1; id <= 8; ++id) EXPECT_TRUE(d.partition().region_of(id).has_value()) << id;
  // Robot 1's next status: its job again, with the next jobs of its region in the new plan.
  auto s = status(1, 0.5, 0.0, 1.0, TaskStatus::travelling);
  s.current_job = first[0].job.id;
  const auto again = of_type<JobAssignment>(d.handle(s, 1.0));
  ASSERT_EQ(again.size(), 1U);
  EXPECT_EQ(again[0].job.id, first[0].job.id);
  ASSERT_FALSE(again[0].ahead.empty());
  for (const auto& j : again[0].ahead) {
    EXPECT_EQ(d.partition().region_of(j.id), d.partition().region_of(first[0].job.id)) << j.id;
  }
  // Only once: the following status says nothing new.
  EXPECT_TRUE(of_type<JobAssignment>(d.handle(s, 2.0)).empty());
}

TEST(PartitionRebuild, ALateRobotOfTheFirstBurstGetsItsRegionWhenTheIntervalEnds) {
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.rebuild_interval_s = 1.0;
  Dispatcher d(c, testing::euclid());
  d.add_jobs(grid_of(6, 4));
  for (RobotId r = 1; r <= 9; ++r) d.handle(request(r, 0, 0), 0.0);
  // Eight regions so far: one more robot is not a quarter more, and the interval is not over.
  EXPECT_EQ(d.partition().regions_requested(), 8U);
  d.tick(0.5);
  EXPECT_EQ(d.partition().regions_requested(), 8U);
  // The interval is over: rebuilt at once, not at the next request (which may come only when
  // the robots are spread over the building).
  d.tick(1.0);
  EXPECT_EQ(d.partition().regions_requested(), 9U);
}

TEST(PartitionGiveBack, AJobGivenBackGoesToSomebodyElseNotToTheSameRobotAgain) {
  DispatcherConfig c = managed(StrategyKind::partition);
  c.partition.regions = 1;  // every job is robot 1's
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(1, 10, 0), job_at(2, 11, 0)});
  const auto first = assigned(d.handle(request(1, 0, 0), 0.0));
  ASSERT_TRUE(first.has_value());
  // It could not get there (a jammed door): as the region's owner it would get it back at
  // once and fail the same way forever.
  d.handle(JobAbandoned{1, *first}, 5.0);
  ASSERT_EQ(d.jobs().state(*first), JobState::open);
  EXPECT_FALSE(d.partition().region_of(*first).has_value());  // anybody's now
  const auto next = assigned(d.handle(request(1, 0, 0), 6.0));
  ASSERT_TRUE(next.has_value());
  EXPECT_NE(*next, *first);
  // Another robot takes it.
  EXPECT_EQ(assigned(d.handle(request(2, 9, 0), 6.0)), *first);
}

TEST(Status, ARobotOnAJobSomebodyElseHoldsIsToldAgain) {
  Dispatcher d = with_line_jobs(managed());
  ASSERT_EQ(assigned(d.handle(request(1, 0, 0), 0.0)), 1U);
  ASSERT_EQ(assigned(d.handle(request(2, 0, 0), 0.0)), 4U);
  // Robot 2 says it is on job 1 (its revocation was lost while it was out of range).
  auto s = status(2, 0.5, 0.0, 1.0, TaskStatus::travelling);
  s.current_job = 1;
  const auto revoked = of_type<JobRevoked>(d.handle(s, 1.0));
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 2U);
  EXPECT_EQ(revoked[0].job, 1U);
  EXPECT_EQ(d.jobs().holder(1), 1U);  // the holder keeps it
  // Its own job named: nothing to say.
  auto own = status(1, 0.5, 0.0, 1.0, TaskStatus::travelling);
  own.current_job = 1;
  EXPECT_TRUE(of_type<JobRevoked>(d.handle(own, 1.0)).empty());
}

}  // namespace
}  // namespace centibots::dispatch
