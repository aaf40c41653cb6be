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

}  // namespace
}  // namespace centibots::dispatch
