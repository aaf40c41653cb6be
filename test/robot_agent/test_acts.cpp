// Every transition of the act state machines (paper Fig. 2), on a fake body.
#include <gtest/gtest.h>

#include "centibots/common/inflation.hpp"
#include "centibots/robot/acts.hpp"
#include "centibots/robot/sweep_view.hpp"
#include "fakes.hpp"

namespace centibots::robot {
namespace {

struct Rig {
  PathPlanner planner{inflate_obstacles(test::room(true), 0.2)};
  test::FakeRobot bot;
  ActParams params;
  double t = 0.0;
  ActStatus step(Act& act) {
    const ActInput in{t, bot.state(), bot.camera()};
    const auto s = act.step(in, bot);
    bot.tick(0.1);
    t += 0.1;
    return s;
  }
  Rig() {
    bot.s.odometry_pose = {2.0, 2.0, 0.0};
  }
};

TEST(GoTo, PlanningDrivingArrived) {
  Rig r;
  GoTo go(r.planner, {8.0, 4.0}, r.params);
  EXPECT_EQ(go.state(), GoTo::Phase::kPlanning);
  EXPECT_EQ(r.step(go), ActStatus::kRunning);
  EXPECT_EQ(go.state(), GoTo::Phase::kDriving);
  ActStatus s = ActStatus::kRunning;
  for (int i = 0; i < 50 && s == ActStatus::kRunning; ++i) s = r.step(go);
  EXPECT_EQ(s, ActStatus::kSucceeded);
  EXPECT_EQ(go.state(), GoTo::Phase::kArrived);
}

TEST(GoTo, UnreachableFails) {
  Rig r;
  const PathPlanner closed(inflate_obstacles(test::room(false), 0.2));
  GoTo go(closed, {8.0, 4.0}, r.params);
  EXPECT_EQ(r.step(go), ActStatus::kFailed);
  EXPECT_EQ(go.state(), GoTo::Phase::kFailed);
}

TEST(GoTo, StuckReplansThenFails) {
  Rig r;
  r.params.stuck_after_s = 1.0;
  r.params.max_replans = 2;
  GoTo go(r.planner, {8.0, 4.0}, r.params);
  ActStatus s = ActStatus::kRunning;
  // The body never moves: follow() is swallowed.
  for (int i = 0; i < 200 && s == ActStatus::kRunning; ++i) {
    const ActInput in{r.t, r.bot.state(), {}};
    r.bot.s.waypoints_done = false;
    s = go.step(in, r.bot);
    r.bot.waypoints.clear();
    r.t += 0.1;
  }
  EXPECT_EQ(s, ActStatus::kFailed);
  EXPECT_EQ(go.replans(), 2);
}

TEST(GoTo, BumpedEvadesThenReplans) {
  Rig r;
  GoTo go(r.planner, {8.0, 4.0}, r.params);
  r.step(go);
  r.bot.waypoints.clear();
  r.bot.s.waypoints_done = false;
  r.bot.s.bumped = true;
  for (int i = 0; i < 15 && go.state() != GoTo::Phase::kEvading; ++i) {
    go.step({r.t, r.bot.state(), {}}, r.bot);
    r.t += 0.1;
  }
  EXPECT_EQ(go.state(), GoTo::Phase::kEvading);
  EXPECT_LT(r.bot.v, 0.0);
  r.bot.s.bumped = false;
  for (int i = 0; i < 20 && go.state() == GoTo::Phase::kEvading; ++i) {
    go.step({r.t, r.bot.state(), {}}, r.bot);
    r.t += 0.1;
  }
  EXPECT_EQ(go.state(), GoTo::Phase::kPlanning);
}

// A 1 m corridor along y = 0.6 m under a wall, open above it at x in [0.5, 1.5] m (behind the
// robot), at the far end, and (near_gap) just past the goal too.
OccupancyGrid corridor_under_a_wall(bool near_gap) {
  OccupancyGrid g(400, 100, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 400; ++x) {
      const bool border = x == 0 || y == 0 || x == 399 || y == 99;
      const bool gap = (x >= 5 && x < 15) || x >= 360 || (near_gap && x >= 110 && x < 120);
      const bool wall = (y == 11 || y == 12) && !gap;
      if (border || wall) g.set({x, y}, OccupancyGrid::kOccupied);
    }
  }
  return g;
}

// Pressed against a body ahead in the corridor for longer than evade_after_bumped_s, `bumps`
// times at the same place (the body does not move): each time the act backs off and plans
// again, keeping clear of where it bumped. The highest y of the last plan.
double replanned_after_bumps_max_y(const PathPlanner& planner, int bumps = 1) {
  test::FakeRobot bot;
  ActParams params;
  params.evade_s = 0.5;  // the bumps' memory outlasts them all
  GoTo go(planner, {10.0, 0.6}, params);
  double t = 0.0;
  double max_y = 0.0;
  for (int bump = 0; bump < bumps; ++bump) {
    bot.s.odometry_pose = {2.0, 0.6, 0.0};  // back where the body stops it
    go.step({t, bot.state(), {}}, bot);
    bot.waypoints.clear();  // the body stays where it is
    bot.s.waypoints_done = false;
    bot.s.bumped = true;
    for (int i = 0; i < 20 && go.state() != GoTo::Phase::kEvading; ++i) {
      go.step({t, bot.state(), {}}, bot);
      t += 0.1;
    }
    EXPECT_EQ(go.state(), GoTo::Phase::kEvading);
    bot.s.odometry_pose.x_m = 1.7;  // backed off (the fake body does not integrate velocity)
    bot.s.bumped = false;
    for (int i = 0; i < 30 && go.state() != GoTo::Phase::kDriving; ++i) {
      go.step({t, bot.state(), {}}, bot);
      bot.waypoints.clear();
      bot.s.waypoints_done = false;
      t += 0.1;
    }
    EXPECT_EQ(go.state(), GoTo::Phase::kDriving);
    max_y = 0.0;
    if (const auto* cells = go.planned_path())
      for (const auto& c : *cells) max_y = std::max(max_y, c.y());
  }
  return max_y;
}

TEST(GoTo, AfterABumpAShortWayRoundIsTakenALongOneIsNot) {
  // Round through the gap just past the goal: a few metres more, taken.
  const PathPlanner near(inflate_obstacles(corridor_under_a_wall(true), 0.2));
  EXPECT_GT(replanned_after_bumps_max_y(near), 1.3);
  // Round only by the far end, 60 m more: the corridor as the map has it (the body is a
  // robot, and a crowd moves on).
  const PathPlanner far(inflate_obstacles(corridor_under_a_wall(false), 0.2));
  EXPECT_LT(replanned_after_bumps_max_y(far), 1.1);
}

TEST(GoTo, BumpedIntoTheSameBodyAgainAndAgainItTakesTheLongWayRound) {
  // The body did not move on (a guard on its post): the corridor would jam the act for good.
  const PathPlanner far(inflate_obstacles(corridor_under_a_wall(false), 0.2));
  const int before = ActParams{}.bumps_before_long_way;
  EXPECT_LT(replanned_after_bumps_max_y(far, before), 1.1);  // a crowd may yet move on
  EXPECT_GT(replanned_after_bumps_max_y(far, before + 1), 1.3);
}

TEST(RotateAct, StartingTurningDone) {
  Rig r;
  RotateAct rot(M_PI, r.params);
  EXPECT_EQ(rot.state(), RotateAct::Phase::kStarting);
  r.step(rot);
  EXPECT_EQ(rot.state(), RotateAct::Phase::kTurning);
  EXPECT_GT(r.bot.w_radps, 0.0);
  ActStatus s = ActStatus::kRunning;
  int ticks = 0;
  for (; ticks < 100 && s == ActStatus::kRunning; ++ticks) s = r.step(rot);
  EXPECT_EQ(s, ActStatus::kSucceeded);
  EXPECT_EQ(rot.state(), RotateAct::Phase::kDone);
  EXPECT_GE(ticks * 0.1 * r.params.rotate_rate_radps, M_PI - 0.11);
}

TEST(SearchForAct, TravelsSweepsAndSeesTheOoi) {
  Rig r;
  SearchForAct act(r.planner, {8.0, 4.0}, r.params);
  EXPECT_EQ(act.state(), SearchForAct::Phase::kTravelling);
  ActStatus s = ActStatus::kRunning;
  for (int i = 0; i < 50 && act.state() == SearchForAct::Phase::kTravelling; ++i) s = r.step(act);
  EXPECT_EQ(act.state(), SearchForAct::Phase::kSweeping);
  r.bot.seen = {{7, true, 0.0, {9.0, 4.0}}};
  r.step(act);
  r.bot.seen.clear();
  for (int i = 0; i < 200 && s == ActStatus::kRunning; ++i) s = r.step(act);
  EXPECT_EQ(s, ActStatus::kSucceeded);
  EXPECT_EQ(act.state(), SearchForAct::Phase::kDone);
  ASSERT_TRUE(act.ooi_seen_m().has_value());
  EXPECT_DOUBLE_EQ(act.ooi_seen_m()->x(), 9.0);
}

// The sweep turns all around (the paper's 360 degrees, the default) or, when asked, less the
// camera's field of view: the view at its start and at its end covers the rest.
TEST(SearchForAct, TheSweepTurnsAllAroundLessWhatTheCameraSeesAtOnce) {
  for (const double fov_rad : {0.0, M_PI / 3.0}) {
    Rig r;
    r.params.camera_fov_rad = fov_rad;
    SearchForAct act(r.planner, {2.5, 2.0}, r.params);
    // The step that arrives starts the turn (and the tick after it turns): count from before.
    double yaw = r.bot.s.odometry_pose.yaw_rad;
    for (int i = 0; i < 50 && act.state() == SearchForAct::Phase::kTravelling; ++i) {
      yaw = r.bot.s.odometry_pose.yaw_rad;
      r.step(act);
    }
    ASSERT_EQ(act.state(), SearchForAct::Phase::kSweeping);
    double turned = std::remainder(r.bot.s.odometry_pose.yaw_rad - yaw, 2.0 * M_PI);
    yaw = r.bot.s.odometry_pose.yaw_rad;
    ActStatus s = ActStatus::kRunning;
    for (int i = 0; i < 300 && s == ActStatus::kRunning; ++i) {
      s = r.step(act);
      turned += std::remainder(r.bot.s.odometry_pose.yaw_rad - yaw, 2.0 * M_PI);
      yaw = r.bot.s.odometry_pose.yaw_rad;
    }
    ASSERT_EQ(s, ActStatus::kSucceeded);
    // The act stops the turn on the tick it measures enough: one tick's turn of slack.
    const double step_rad = 0.1 * r.params.rotate_rate_radps;
    EXPECT_GE(std::abs(turned), 2.0 * M_PI - fov_rad - 1e-9) << fov_rad;
    EXPECT_LE(std::abs(turned), 2.0 * M_PI - fov_rad + step_rad + 1e-9) << fov_rad;
  }
}

TEST(SearchForAct, UnreachableNodeFails) {
  Rig r;
  const PathPlanner closed(inflate_obstacles(test::room(false), 0.2));
  SearchForAct act(closed, {8.0, 4.0}, r.params);
  EXPECT_EQ(r.step(act), ActStatus::kFailed);
  EXPECT_EQ(act.state(), SearchForAct::Phase::kFailed);
}

/// Steps `act` with a body that never moves (follow() is swallowed): every drive gets stuck.
ActStatus step_stuck(Rig& r, Act& act, int steps) {
  ActStatus s = ActStatus::kRunning;
  for (int i = 0; i < steps && s == ActStatus::kRunning; ++i) {
    const ActInput in{r.t, r.bot.state(), {}};
    r.bot.s.waypoints_done = false;
    s = act.step(in, r.bot);
    r.bot.waypoints.clear();
    r.t += 0.1;
  }
  return s;
}

/// A rig whose drives give up fast (one replan after 1 s without progress).
Rig quick_to_give_up() {
  Rig r;
  r.params.stuck_after_s = 1.0;
  r.params.max_replans = 1;
  return r;
}

TEST(SweepView, IsWholeAtTheNodeHighInTheSameRoomAndLowAcrossAWall) {
  const Rig r;
  EXPECT_DOUBLE_EQ(shared_sweep_view(r.planner, {8.0, 3.0}, {8.0, 3.0}, 5.0), 1.0);
  // Three metres apart in the same room (the right one, x > 5 m): nearly the same view.
  EXPECT_GE(shared_sweep_view(r.planner, {6.0, 3.0}, {9.0, 3.0}, 5.0), 0.8);
  // One metre apart, the wall at x = 5 m between: each sees its own room.
  EXPECT_LT(shared_sweep_view(r.planner, {4.5, 1.0}, {5.5, 1.0}, 5.0), 0.3);
  // Through the door from the other room: a wedge of the node's room only.
  EXPECT_LT(shared_sweep_view(r.planner, {3.5, 3.0}, {8.0, 3.0}, 5.0), 0.5);
  // Off the map: no view at all.
  EXPECT_DOUBLE_EQ(shared_sweep_view(r.planner, {-5.0, -5.0}, {8.0, 3.0}, 5.0), 0.0);
}

TEST(SearchForAct, StoppedShortInTheNodesRoomItSweepsFromWhereItStands) {
  Rig r = quick_to_give_up();
  // 3 m short of the node in the same room (within near_enough_m): the sweep from here sees
  // what one at the node would.
  r.bot.s.odometry_pose = {6.0, 3.0, 0.0};
  SearchForAct act(r.planner, {9.0, 3.0}, r.params);
  step_stuck(r, act, 200);
  EXPECT_EQ(act.state(), SearchForAct::Phase::kSweeping);
  EXPECT_TRUE(act.swept_from_sight());
}

TEST(SearchForAct, StoppedShortThroughADoorItGivesTheJobBack) {
  Rig r = quick_to_give_up();
  // 4.5 m away, looking through the door into the node's room: a wedge of it, not a search.
  r.bot.s.odometry_pose = {3.5, 3.0, 0.0};
  SearchForAct act(r.planner, {8.0, 3.0}, r.params);
  EXPECT_EQ(step_stuck(r, act, 200), ActStatus::kFailed);
  EXPECT_FALSE(act.swept_from_sight());
  EXPECT_EQ(act.failure(), "stopped short of the node, without its view");
}

TEST(SearchForAct, ANodeBehindAWallIsNotSweptFromSight) {
  Rig r = quick_to_give_up();
  // 2 m away (within near_enough_m) but behind the wall at x = 5 m (the door is at
  // y 2.5..3.5 m): the corridor-beside-a-room case that once missed the OOI.
  r.bot.s.odometry_pose = {4.0, 1.0, 0.0};
  SearchForAct act(r.planner, {6.0, 1.0}, r.params);
  EXPECT_EQ(step_stuck(r, act, 200), ActStatus::kFailed);
  EXPECT_EQ(act.state(), SearchForAct::Phase::kFailed);
  EXPECT_FALSE(act.swept_from_sight());
}

TEST(GoTo, GivingUpNearAGoalBehindAWallFails) {
  Rig r = quick_to_give_up();
  r.bot.s.odometry_pose = {4.0, 1.0, 0.0};
  GoTo go(r.planner, {6.0, 1.0}, r.params);
  EXPECT_EQ(step_stuck(r, go, 200), ActStatus::kFailed);
  EXPECT_FALSE(go.stopped_short());
}

TEST(GoTo, GivingUpNearAGoalInSightCountsItReached) {
  Rig r = quick_to_give_up();
  r.bot.s.odometry_pose = {6.0, 3.0, 0.0};
  GoTo go(r.planner, {9.0, 3.0}, r.params);
  EXPECT_EQ(step_stuck(r, go, 200), ActStatus::kSucceeded);
  EXPECT_TRUE(go.stopped_short());
}

TEST(GuardAct, TravelsThenHoldsPost) {
  Rig r;
  GuardAct guard(r.planner, {3.0, 4.0}, r.params);
  EXPECT_EQ(guard.name(), "guard");
  ActStatus s = ActStatus::kRunning;
  for (int i = 0; i < 50 && s == ActStatus::kRunning; ++i) s = r.step(guard);
  EXPECT_EQ(s, ActStatus::kSucceeded);
  EXPECT_TRUE(guard.reached());
  EXPECT_EQ(r.step(guard), ActStatus::kSucceeded);  // keeps holding
  EXPECT_EQ(guard.state(), GuardAct::Phase::kOnPost);
}

TEST(GuardAct, LeavesToReportThenComesBackToWhereItStood) {
  Rig r;
  GuardAct guard(r.planner, {3.0, 4.0}, r.params);
  EXPECT_FALSE(guard.leave_to_report({8.0, 4.0}));  // travelling: no post to leave yet
  for (int i = 0; i < 50 && !guard.reached(); ++i) r.step(guard);
  ASSERT_TRUE(guard.reached());
  for (int i = 0; i < 50 && guard.state() != GuardAct::Phase::kOnPost; ++i) r.step(guard);
  const Eigen::Vector2d held = r.bot.s.odometry_pose.position();
  EXPECT_FALSE(guard.back_to_post());  // not away
  EXPECT_EQ(guard.report_trips(), 0);
  ASSERT_TRUE(guard.leave_to_report({8.0, 4.0}));
  EXPECT_EQ(guard.state(), GuardAct::Phase::kReporting);
  EXPECT_EQ(guard.report_trips(), 1);
  EXPECT_FALSE(guard.leave_to_report({8.0, 4.0}));  // away already
  // Away, the act still counts as arrived (the brain reported it once and for all).
  for (int i = 0; i < 100 && !guard.report_drive_ended_s(); ++i) EXPECT_EQ(r.step(guard), ActStatus::kSucceeded);
  ASSERT_TRUE(guard.report_drive_ended_s().has_value());
  EXPECT_GT((r.bot.s.odometry_pose.position() - held).norm(), 3.0);
  ASSERT_TRUE(guard.back_to_post());
  EXPECT_EQ(guard.state(), GuardAct::Phase::kBackToPost);
  for (int i = 0; i < 100 && guard.state() != GuardAct::Phase::kOnPost; ++i) r.step(guard);
  EXPECT_EQ(guard.state(), GuardAct::Phase::kOnPost);
  EXPECT_LE((r.bot.s.odometry_pose.position() - held).norm(), r.params.goal_tolerance_m + 0.3);
}

TEST(GuardAct, ReplaceNamesTheRelievedGuardAndFailsWhenUnreachable) {
  Rig r;
  const PathPlanner closed(inflate_obstacles(test::room(false), 0.2));
  GuardAct rep(closed, {8.0, 4.0}, r.params, 42U);
  EXPECT_EQ(rep.name(), "replace");
  EXPECT_EQ(rep.relieves(), 42U);
  EXPECT_EQ(r.step(rep), ActStatus::kFailed);
  EXPECT_EQ(rep.state(), GuardAct::Phase::kFailed);
}

TEST(VideoAct, FacesThenFilms) {
  Rig r;
  VideoAct v(M_PI / 2, r.params);
  r.step(v);
  EXPECT_EQ(v.state(), VideoAct::Phase::kFacing);
  for (int i = 0; i < 50 && v.state() == VideoAct::Phase::kFacing; ++i) r.step(v);
  EXPECT_EQ(v.state(), VideoAct::Phase::kFilming);
  EXPECT_NEAR(r.bot.s.odometry_pose.yaw_rad, M_PI / 2, 0.2);
  r.bot.s.odometry_pose.yaw_rad = 0.0;  // pushed away: faces again
  r.step(v);
  EXPECT_EQ(v.state(), VideoAct::Phase::kFacing);
}

TEST(TrackAct, LooksFollowsAndLoses) {
  Rig r;
  r.params.track_lost_after_s = 1.0;
  TrackAct track(5, r.params);
  r.step(track);
  EXPECT_EQ(track.state(), TrackAct::Phase::kLooking);
  r.bot.seen = {{5, false, 0.2, {6.0, 2.5}}};
  EXPECT_EQ(r.step(track), ActStatus::kRunning);
  EXPECT_EQ(track.state(), TrackAct::Phase::kFollowing);
  EXPECT_GT(r.bot.v, 0.0);
  r.bot.seen.clear();
  ActStatus s = ActStatus::kRunning;
  for (int i = 0; i < 30 && s == ActStatus::kRunning; ++i) s = r.step(track);
  EXPECT_EQ(s, ActStatus::kFailed);
  EXPECT_EQ(track.state(), TrackAct::Phase::kLost);
}

TEST(SearchRoomAct, VisitsEveryPoint) {
  Rig r;
  SearchRoomAct room(r.planner, {{3.0, 3.0}, {4.0, 1.5}}, r.params);
  ActStatus s = ActStatus::kRunning;
  for (int i = 0; i < 500 && s == ActStatus::kRunning; ++i) s = r.step(room);
  EXPECT_EQ(s, ActStatus::kSucceeded);
  EXPECT_EQ(room.state(), SearchRoomAct::Phase::kDone);
  EXPECT_EQ(room.visited(), 2U);
}

class ListMapper final : public MapperBehaviour {
 public:
  std::vector<Eigen::Vector2d> goals;
  std::optional<Eigen::Vector2d> next_goal(const Pose2&) override {
    if (goals.empty()) return std::nullopt;
    auto g = goals.front();
    goals.erase(goals.begin());
    return g;
  }
};

TEST(MapAct, AsksTravelsUntilNoFrontierLeft) {
  Rig r;
  ListMapper mapper;
  mapper.goals = {{3.0, 3.0}, {8.0, 4.0}};
  MapAct map(r.planner, mapper, r.params);
  r.step(map);
  EXPECT_EQ(map.state(), MapAct::Phase::kTravelling);
  ActStatus s = ActStatus::kRunning;
  for (int i = 0; i < 200 && s == ActStatus::kRunning; ++i) s = r.step(map);
  EXPECT_EQ(s, ActStatus::kSucceeded);
  EXPECT_EQ(map.state(), MapAct::Phase::kDone);
  EXPECT_NEAR(r.bot.s.odometry_pose.x_m, 8.0, 0.3);
}

}  // namespace
}  // namespace centibots::robot
