// Protect stage: a guard low on battery or dead is replaced by an idle robot (replace act).
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace centibots::dispatch {
namespace {
using testing::job_at;
using testing::of_type;
using testing::request;
using testing::status;

DispatcherConfig protect_config() {
  DispatcherConfig c;
  c.strategy = StrategyKind::closest;
  c.nearby.enabled = false;
  c.requeue_after_s = 100.0;
  c.protect.enabled = true;
  c.protect.replace_below_battery = 0.25;
  c.protect.guard_silent_after_s = 10.0;
  return c;
}

// Robot 1 guards post 1 at (10, 0); robots 2 (near) and 3 (far) are idle.
Dispatcher guarded() {
  Dispatcher d(protect_config(), testing::euclid());
  d.add_jobs({job_at(1, 10, 0, JobKind::guard)});
  EXPECT_EQ(of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0)).size(), 1U);
  d.handle(JobDone{1, 1}, 20.0);
  EXPECT_EQ(d.guards().occupant(1), 1U);
  d.handle(status(1, 10, 0, 0.9, TaskStatus::working), 21.0);
  d.handle(status(2, 8, 0), 21.0);
  d.handle(status(3, -40, 0), 21.0);
  return d;
}

TEST(Protect, AGuardLowOnBatteryIsReplacedByTheClosestIdleRobot) {
  Dispatcher d = guarded();
  EXPECT_TRUE(of_type<JobAssignment>(d.tick(21.5)).empty());  // all is well
  d.handle(status(1, 10, 0, 0.2, TaskStatus::working), 22.0);
  const auto a = of_type<JobAssignment>(d.tick(22.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].robot, 2U);
  EXPECT_EQ(a[0].job.kind, JobKind::replace);
  EXPECT_EQ(a[0].job.replaces, 1U);
  EXPECT_EQ(a[0].job.position_m, (Point2{10, 0}));
  EXPECT_TRUE(of_type<JobAssignment>(d.tick(23.0)).empty());  // one replacement per post
  EXPECT_EQ(d.stats().replacements_created, 1U);

  const auto relieve = of_type<Relieve>(d.handle(JobDone{2, a[0].job.id}, 30.0));
  ASSERT_EQ(relieve.size(), 1U);
  EXPECT_EQ(relieve[0].robot, 1U);
  EXPECT_EQ(relieve[0].replaced_by, 2U);
  EXPECT_EQ(relieve[0].post, 1U);
  EXPECT_EQ(d.guards().occupant(1), 2U);
  EXPECT_EQ(d.guards().occupied_posts(), 1U);
}

TEST(Protect, ADeadGuardIsReplaced) {
  Dispatcher d = guarded();
  for (double t = 22.0; t <= 31.0; t += 1.0) {
    d.handle(status(2, 8, 0), t);
    d.handle(status(3, -40, 0), t);
    EXPECT_TRUE(of_type<JobAssignment>(d.tick(t)).empty()) << t;
  }
  d.handle(status(2, 8, 0), 31.5);
  const auto a = of_type<JobAssignment>(d.tick(31.5));  // robot 1 silent 10.5 s
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].robot, 2U);
  EXPECT_EQ(a[0].job.replaces, 1U);
}

TEST(Protect, WithNoIdleRobotTheReplacementWaitsAndGoesFirst) {
  Dispatcher d(protect_config(), testing::euclid());
  d.add_jobs({job_at(1, 10, 0, JobKind::guard), job_at(2, 1, 0)});
  const auto first = of_type<JobAssignment>(d.handle(request(1, 10, 0), 0.0));
  ASSERT_EQ(first.size(), 1U);
  ASSERT_EQ(first[0].job.id, 1U);  // closest to (10, 0): the post itself
  d.handle(JobDone{1, 1}, 5.0);
  ASSERT_EQ(d.guards().occupant(1), 1U);
  d.handle(status(1, 10, 0, 0.1, TaskStatus::working), 7.0);
  d.handle(status(4, 0, 0, 0.1), 7.0);  // idle but too weak to take over
  EXPECT_TRUE(of_type<JobAssignment>(d.tick(7.0)).empty());
  ASSERT_EQ(d.jobs().open_jobs().size(), 2U);  // job 2 and the replacement
  EXPECT_EQ(d.jobs().open_jobs()[1].kind, JobKind::replace);
  // A robot that asks gets the replace job before anything else.
  d.add_jobs({job_at(3, 0.5, 0)});
  const auto a = of_type<JobAssignment>(d.handle(request(5, 0, 0), 8.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].job.kind, JobKind::replace);
}

// ---- Posts beyond the base's radio reach: news carried back by the relieved guard (ours).

/// guarded(), then robot 1 falls silent at its post (out of reach): a replace job goes to
/// robot 2, which falls silent too on its way out. Returns the replace job.
Job replacement_under_way(Dispatcher& d) {
  for (double t = 22.0; t <= 31.0; t += 1.0) d.handle(status(2, 8, 0), t);
  const auto a = of_type<JobAssignment>(d.tick(31.5));
  EXPECT_EQ(a.size(), 1U);
  EXPECT_EQ(a.at(0).robot, 2U);
  return a.at(0).job;
}

// Robot 1 guarded post 1 at (10, 0) and was relieved there, beyond reach, by robot 2 (its
// replacement job); robot 1 carried the news back at 60 s (robot 2 seen alive at 50 s).
// Posts known beyond reach are re-checked after 100 s.
struct HandedOver {
  Dispatcher d;
  Job replace;  ///< robot 2's replace job
};
HandedOver handed_over_beyond_reach() {
  DispatcherConfig c = protect_config();
  c.protect.out_of_reach_recheck_s = 100.0;
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(1, 10, 0, JobKind::guard)});
  of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0));
  d.handle(JobDone{1, 1}, 20.0);
  const Job r = replacement_under_way(d);
  d.handle(PostHandover{1, 2, r.id, 50.0}, 60.0);
  return {std::move(d), r};
}

TEST(Protect, ARobotHeardOnAPostBeyondReachHoldsItThoughCarriedNewsNamedAnother) {
  // Robot 3 came to post 1 after robot 2 (the news of that hand-over is still on its way):
  // heard there now, it holds the post, and is not told to leave it.
  auto [d, r] = handed_over_beyond_reach();
  ASSERT_EQ(d.guards().occupant(1), 2U);
  RobotStatus on_post = status(3, 10, 0, 1.0, TaskStatus::working);
  on_post.current_job = 1;
  EXPECT_TRUE(of_type<JobRevoked>(d.handle(on_post, 70.0)).empty());
  EXPECT_EQ(d.guards().occupant(1), 3U);
  // The news of it, when it comes, agrees.
  d.handle(PostHandover{2, 3, 1, 65.0}, 80.0);
  EXPECT_EQ(d.guards().occupant(1), 3U);
  EXPECT_EQ(d.guards().occupied_posts(), 1U);
}

TEST(Protect, ARobotHeardOnAPostInReachHeldByAnotherIsToldItIsNotItsJob) {
  Dispatcher d = guarded();  // robot 1 holds post 1, heard directly
  RobotStatus on_post = status(3, 10, 0, 1.0, TaskStatus::working);
  on_post.current_job = 1;
  const auto revoked = of_type<JobRevoked>(d.handle(on_post, 22.0));
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 3U);
  EXPECT_EQ(d.guards().occupant(1), 1U);
}

TEST(Protect, NewsCarriedBackByTheRelievedGuardUpdatesTheRosterAndFreesIt) {
  Dispatcher d = guarded();
  d.add_jobs({job_at(2, 0, 5)});  // work for the relieved guard
  const Job r = replacement_under_way(d);
  ASSERT_TRUE(d.guards().is_guarding(1));
  // Robot 2 relieved robot 1 on the spot at 50 s; robot 1 brings the news back at 60 s.
  const auto out = d.handle(PostHandover{1, 2, r.id, 50.0}, 60.0);
  EXPECT_TRUE(of_type<Relieve>(out).empty());  // robot 1 knows: it was relieved there
  EXPECT_EQ(d.guards().occupant(1), 2U);
  EXPECT_EQ(d.guards().occupied_posts(), 1U);
  EXPECT_FALSE(d.guards().is_guarding(1));
  EXPECT_EQ(d.jobs().state(r.id), JobState::done);
  EXPECT_EQ(d.jobs().holder(r.id), 2U);
  EXPECT_EQ(d.stats().handovers_heard, 1U);
  // The relieved guard is an ordinary idle robot again: it gets work.
  const auto a = of_type<JobAssignment>(d.handle(request(1, 0, 0), 61.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].job.id, 2U);
  // Robot 2's own report, heard late, changes nothing.
  d.handle(JobDone{2, r.id}, 70.0);
  EXPECT_EQ(d.guards().occupant(1), 2U);
}

TEST(Protect, ARelievedGuardIsFitToReplaceAnother) {
  Dispatcher d = guarded();
  const Job r = replacement_under_way(d);
  d.handle(PostHandover{1, 2, r.id, 50.0}, 60.0);
  // Robot 1 is back at the base, idle; robot 3 (far) and robot 1 are fit.
  d.add_jobs({job_at(5, 1, 1, JobKind::guard)});
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(3, -40, 0), 61.0)).size(), 1U);  // 3 takes post 5
  d.handle(JobDone{3, 5}, 62.0);
  d.handle(status(3, 1, 1, 0.1, TaskStatus::working), 63.0);  // weak: replaced
  d.handle(status(1, 0, 0), 63.0);
  const auto a = of_type<JobAssignment>(d.tick(63.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].robot, 1U);
  EXPECT_EQ(a[0].job.replaces, 3U);
}

TEST(Protect, AHolderKnownAliveFromCarriedNewsIsRecheckedOnlyAfterOutOfReachRecheck) {
  auto [d, r] = handed_over_beyond_reach();
  // Robot 2 is never heard: silence is all its post gives. No replacement for it before the
  // re-check, although it is silent far longer than guard_silent_after_s.
  for (double t = 61.0; t <= 150.0; t += 1.0) {
    d.handle(status(1, 0, 0), t);
    EXPECT_TRUE(of_type<JobAssignment>(d.tick(t)).empty()) << t;
  }
  EXPECT_EQ(d.stats().replacements_created, 1U);
  // Then a replacement goes out to see (a guard that died there must still be replaced).
  d.handle(status(1, 0, 0), 150.5);
  const auto a = of_type<JobAssignment>(d.tick(150.5));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].robot, 1U);
  EXPECT_EQ(a[0].job.replaces, 2U);
}

TEST(Protect, TheRecheckOfAPostBeyondReachWaitsWhileAPostHasNoGuard) {
  auto [d, r] = handed_over_beyond_reach();
  d.add_jobs({job_at(5, -20, 0, JobKind::guard)});  // a post nobody holds yet
  for (double t = 61.0; t <= 200.0; t += 1.0) d.handle(status(1, 0, 0), t);
  // No re-check yet: the idle robot goes to the empty post instead (post_assignment.hpp).
  const auto first = of_type<JobAssignment>(d.tick(200.0));
  ASSERT_EQ(first.size(), 1U);
  EXPECT_EQ(first[0].robot, 1U);
  EXPECT_EQ(first[0].job.id, 5U);
  EXPECT_EQ(d.stats().replacements_created, 1U);
  // Robot 1 takes the empty post; then the re-check goes out, to the next idle robot.
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(1, 0, 0), 201.0)).size(), 1U);
  d.handle(status(3, 0, 0), 201.0);
  const auto a = of_type<JobAssignment>(d.tick(201.0));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].robot, 3U);
  EXPECT_EQ(a[0].job.replaces, 2U);
}

TEST(Protect, FresherNewsOfTheHolderPostponesTheRecheck) {
  auto [d, r] = handed_over_beyond_reach();
  d.handle(PostHandover{1, 2, r.id, 90.0}, 95.0);  // the same news again, the holder seen later
  for (double t = 96.0; t <= 189.0; t += 1.0) {
    d.handle(status(1, 0, 0), t);
    EXPECT_TRUE(of_type<JobAssignment>(d.tick(t)).empty()) << t;
  }
  d.handle(status(1, 0, 0), 190.5);
  EXPECT_EQ(of_type<JobAssignment>(d.tick(190.5)).size(), 1U);
}

TEST(Protect, OldNewsArrivingLateDoesNotUndoANewerHandover) {
  Dispatcher d = guarded();
  const Job r = replacement_under_way(d);
  // Robot 3 took over from robot 2 at 80 s (a second replacement, say); its news is back first.
  d.handle(PostHandover{2, 3, r.id, 80.0}, 90.0);
  ASSERT_EQ(d.guards().occupant(1), 3U);
  // Robot 1's older news (relieved by robot 2 at 50 s) arrives only now.
  d.handle(PostHandover{1, 2, r.id, 50.0}, 95.0);
  EXPECT_EQ(d.guards().occupant(1), 3U);
  EXPECT_FALSE(d.guards().is_guarding(1));
  EXPECT_FALSE(d.guards().is_guarding(2));
}

TEST(Protect, AGuardThatAsksForWorkHasLeftItsPostWhichGetsAGuardAgain) {
  Dispatcher d = guarded();
  // Robot 1 asks for work: a guard never does, so it has left (its news lost on the way).
  d.handle(request(1, 5, 0), 22.0);
  EXPECT_FALSE(d.guards().is_guarding(1));
  EXPECT_EQ(d.guards().occupied_posts(), 0U);
  d.handle(status(2, 8, 0), 22.0);
  const auto a = of_type<JobAssignment>(d.tick(22.5));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0].job.kind, JobKind::replace);
  EXPECT_EQ(a[0].job.position_m, (Point2{10, 0}));
  EXPECT_FALSE(a[0].job.replaces.has_value());  // nobody to relieve there
  d.handle(JobDone{a[0].robot, a[0].job.id}, 30.0);
  EXPECT_EQ(d.guards().occupant(1), a[0].robot);
}

/// When the holder of a guard job at (x_m, 0), last heard at the start (0, 0), is presumed
/// gone: requeue_after_s after the drive there and back to the start (Dispatcher::
/// silence_allowed_s; the start is the config's, (0, 0)).
double post_holder_silent_after_s(const DispatcherConfig& c, double x_m) {
  return c.requeue_after_s + 2.0 * x_m / c.partition.speed_mps;
}

TEST(Protect, AGuardOnItsPostKeepsItWhenTheJobWentToAnotherRobotMeanwhile) {
  Dispatcher d(protect_config(), testing::euclid());
  d.add_jobs({job_at(1, 10, 0, JobKind::guard)});
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0)).size(), 1U);
  // Robot 1 is out of reach on its way: the job goes back in the queue, to robot 2.
  const double t = post_holder_silent_after_s(protect_config(), 10.0) + 1.0;
  d.tick(t);
  ASSERT_TRUE(d.jobs().is_open(1));
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(2, 0, 0), t + 1.0)).size(), 1U);
  // Robot 1 is heard again, on the post (working): its status arrives before its JobDone.
  RobotStatus s = status(1, 10, 0, 0.9, TaskStatus::working);
  s.current_job = 1;
  const auto out = d.handle(s, t + 9.0);
  const auto revoked = of_type<JobRevoked>(out);
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 2U);  // the one still on its way is told, not the guard
  EXPECT_EQ(d.guards().occupant(1), 1U);
  EXPECT_EQ(d.jobs().state(1), JobState::done);
}

TEST(Protect, NewsOfAGuardJobWhoseCompletionWasNeverHeardRecordsThePost) {
  Dispatcher d(protect_config(), testing::euclid());
  d.add_jobs({job_at(1, 10, 0, JobKind::guard)});
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0)).size(), 1U);
  const double t = post_holder_silent_after_s(protect_config(), 10.0) + 1.0;
  d.tick(t);  // robot 1 silent: the guard job is re-queued ...
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(2, 0, 0), t + 1.0)).size(), 1U);  // ... to robot 2
  // Robot 2 got there and relieved robot 1, whose JobDone was never heard.
  d.handle(PostHandover{1, 2, 1, t + 29.0}, t + 39.0);
  EXPECT_EQ(d.guards().occupant(1), 2U);
  EXPECT_EQ(d.jobs().state(1), JobState::done);
  EXPECT_EQ(d.jobs().holder(1), 2U);
}

TEST(Protect, ARobotSentToAPostIsGivenTheDriveThereAndBackBeforeItsJobIsRequeued) {
  // A robot on its way to a post beyond reach is silent until it has been there and come back
  // into reach to report (robot::RobotBrain::report_arrival); a search job's holder is not.
  const DispatcherConfig c = protect_config();
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(1, 30, 0, JobKind::guard)});
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0)).size(), 1U);
  d.add_jobs({job_at(2, 30, 0)});
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(2, 0, 0), 0.0)).size(), 1U);
  const double post_s = post_holder_silent_after_s(c, 30.0);
  ASSERT_GT(post_s, c.requeue_after_s + 1.0);
  d.tick(c.requeue_after_s + 1.0);
  EXPECT_TRUE(d.jobs().is_open(2));  // the search job goes back
  EXPECT_EQ(d.jobs().holder(1), 1U);  // the post does not
  d.tick(post_s - 1.0);
  EXPECT_EQ(d.jobs().holder(1), 1U);
  const auto out = d.tick(post_s + 1.0);
  EXPECT_TRUE(d.jobs().is_open(1));  // robot 1 has had its time: gone, presumably
  const auto revoked = of_type<JobRevoked>(out);
  ASSERT_EQ(revoked.size(), 1U);
  EXPECT_EQ(revoked[0].robot, 1U);
  EXPECT_EQ(revoked[0].reason, RevokeReason::silent);
}

TEST(Protect, AGuardsOwnReportOfItsArrivalFromAfarMarksItsPostBeyondReach) {
  // Its arrival unheard, the guard drove back into reach to report it, as news of itself
  // (robot::RobotBrain::report_arrival), and went back: its silence on the post from then on
  // is no sign of death (as after a hand-over carried back, out_of_reach_recheck_s).
  DispatcherConfig c = protect_config();
  c.protect.out_of_reach_recheck_s = 1000.0;
  Dispatcher d(c, testing::euclid());
  d.add_jobs({job_at(1, 10, 0, JobKind::guard)});
  ASSERT_EQ(of_type<JobAssignment>(d.handle(request(1, 0, 0), 0.0)).size(), 1U);
  d.handle(PostHandover{1, 1, 1, 30.0}, 40.0);
  EXPECT_EQ(d.guards().occupant(1), 1U);
  EXPECT_EQ(d.jobs().state(1), JobState::done);
  EXPECT_EQ(d.jobs().holder(1), 1U);
  // Its JobDone, re-sent with the news, is acknowledged (the robot stops re-sending it).
  const auto ack = of_type<ClaimAccepted>(d.handle(JobDone{1, 1}, 40.1));
  ASSERT_EQ(ack.size(), 1U);
  EXPECT_TRUE(ack[0].acknowledges_done);
  d.handle(status(2, 0, 0), 41.0);  // an idle robot that could replace it
  for (double t = 41.0; t <= 40.0 + 10.0 * c.protect.guard_silent_after_s; t += 1.0) {
    d.handle(status(2, 0, 0), t);
    EXPECT_TRUE(of_type<JobAssignment>(d.tick(t)).empty()) << t;
  }
  EXPECT_EQ(d.stats().replacements_created, 0U);
  EXPECT_EQ(d.guards().occupant(1), 1U);
}

TEST(Protect, NewsOfAJobThatIsNoPostIsIgnored) {
  Dispatcher d = guarded();
  d.add_jobs({job_at(9, 3, 3)});
  d.handle(PostHandover{2, 3, 9, 30.0}, 31.0);  // a search job
  d.handle(PostHandover{2, 3, 12345, 30.0}, 31.0);  // unknown
  EXPECT_EQ(d.stats().handovers_heard, 0U);
  EXPECT_EQ(d.stats().unknown_completions, 2U);
  EXPECT_EQ(d.guards().occupant(1), 1U);
  EXPECT_TRUE(d.jobs().is_open(9));
}

}  // namespace
}  // namespace centibots::dispatch
