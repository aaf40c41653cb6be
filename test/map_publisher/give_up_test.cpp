// When a mapper gives a goal up and when it ends (issue 6, session 7): a robot wedged
// against a corner gave up goal after goal as "stuck", until every reachable frontier was
// blacklisted and it reported no frontier with most of willow_garage unmapped. Now a goal
// given up as stuck is tried again (after the robot reached another goal, or before the
// mapper would end on it) up to max_stuck_tries; a robot off the inflated free space first
// backs off far enough that the waypoint follower does not skip the back-off; a robot that
// was stuck first backs straight away from the nearest wall; and mapping still ends once
// every frontier has been looked at from up close.
#include <gtest/gtest.h>

#include "centibots/mapping/mapper.hpp"
#include "test_grids.hpp"

namespace centibots::mapping {
namespace {

constexpr double kRes = 0.1;

using testing::corridor;

MapperParams params() {
  MapperParams p;
  p.planning_resolution_m = kRes;
  return p;
}

TEST(MapperGivingUp, AStuckGoalIsTriedAgainBeforeTheMapperEnds) {
  const MapperParams p = params();
  ASSERT_GE(p.max_stuck_tries, 2);
  const PlanningView view = build_planning_view(corridor(), p);
  MapperBehaviour m(1, p);
  const MapperPose wedged{4.0, 0.7, 0.0};
  std::vector<Eigen::Vector2d> goals{m.decide(view, wedged, 0.0, {}).goal_m};
  ASSERT_EQ(m.status(), MapperStatus::kExploring);
  // The robot never moves: goal after goal is given up as stuck.
  double t = 1.0;
  for (; t < 1000.0 * p.stuck_period_s && m.status() == MapperStatus::kExploring; t += 1.0) {
    if (!m.needs_goal(t, wedged, false, &view.coarse)) continue;
    const MapperDecision d = m.decide(view, wedged, t, {});
    if (d.status == MapperStatus::kExploring) goals.push_back(d.goal_m);
  }
  // It ends (a wedged robot does not try forever) ...
  EXPECT_EQ(m.status(), MapperStatus::kNoFrontier) << "still exploring at t = " << t << " s";
  // ... but only after a goal it had given up was chosen again.
  bool retried = false;
  for (std::size_t i = 0; i < goals.size() && !retried; ++i)
    for (std::size_t j = i + 1; j < goals.size(); ++j)
      if ((goals[i] - goals[j]).norm() < p.blacklist_radius_m) retried = true;
  EXPECT_TRUE(retried);
}

TEST(MapperGivingUp, ReachingAGoalForgetsTheStuckOnes) {
  const MapperParams p = params();
  const PlanningView view = build_planning_view(corridor(), p);
  MapperBehaviour m(1, p);
  const MapperPose at{5.0, 0.7, 0.0};
  const MapperDecision d = m.decide(view, at, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  ASSERT_TRUE(m.needs_goal(p.stuck_period_s + 1.0, at, false, &view.coarse));
  EXPECT_EQ(m.stuck_list_size(), 1u);
  const MapperDecision next = m.decide(view, at, p.stuck_period_s + 1.0, {});
  ASSERT_EQ(next.status, MapperStatus::kExploring);
  const MapperPose there{next.goal_m.x(), next.goal_m.y(), 0.0};
  ASSERT_TRUE(m.needs_goal(p.stuck_period_s + 2.0, there, true, &view.coarse));
  EXPECT_EQ(m.stuck_list_size(), 0u);
  EXPECT_EQ(m.blacklist_size(), 1u);
}

TEST(MapperGivingUp, EndsOnceEveryFrontierWasReached) {
  // Frontiers the laser cannot resolve (the corridor ends stay unknown whatever the robot
  // does here): mapping ends once the robot has stood at each of them.
  const MapperParams p = params();
  const PlanningView view = build_planning_view(corridor(), p);
  MapperBehaviour m(1, p);
  MapperPose at{5.0, 0.7, 0.0};
  double t = 0.0;
  int goals = 0;
  for (; goals < 50; ++goals) {
    const MapperDecision d = m.decide(view, at, t, {});
    if (d.status == MapperStatus::kNoFrontier) break;
    at = {d.goal_m.x(), d.goal_m.y(), 0.0};
    t += 1.0;
    ASSERT_TRUE(m.needs_goal(t, at, true, &view.coarse));
  }
  EXPECT_LT(goals, 50) << "never ended";
  EXPECT_GE(goals, 2);  // both ends were visited
  EXPECT_EQ(m.status(), MapperStatus::kNoFrontier);
}

TEST(MapperGivingUp, ARobotPressedAgainstAWallBacksOffBeyondTheFollowerTolerance) {
  const MapperParams p = params();
  const PlanningView view = build_planning_view(corridor(), p);
  MapperBehaviour m(1, p);
  // 0.26 m from the wall at y = 0.1 m: the body touches it; the inflated free space starts
  // 0.35 m from the wall.
  const MapperPose pressed{5.0, 0.36, 0.0};
  ASSERT_FALSE(view.inflated.is_free(view.inflated.cell_at({pressed.x_m, pressed.y_m})));
  const MapperDecision d = m.decide(view, pressed, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  ASSERT_FALSE(d.waypoints_m.empty());
  const Eigen::Vector2d first = d.waypoints_m.front();
  EXPECT_TRUE(view.inflated.is_free(view.inflated.cell_at(first)));
  EXPECT_GE((first - Eigen::Vector2d(pressed.x_m, pressed.y_m)).norm(), p.backoff_m - 1e-9);
  EXPECT_GT(first.y(), pressed.y_m);  // away from the wall
}

TEST(MapperGivingUp, AfterBeingStuckThePathStartsStraightAwayFromTheWall) {
  // Stuck on the inflated free space (a wall corner the map had too thin, a table leg): the
  // path it planned from there is what it could not follow, so it first backs off the wall.
  const MapperParams p = params();
  const PlanningView view = build_planning_view(corridor(), p);
  MapperBehaviour m(1, p);
  const MapperPose at{5.0, 0.45, 0.0};  // 0.35 m off the wall at y = 0.1 m
  ASSERT_EQ(m.decide(view, at, 0.0, {}).status, MapperStatus::kExploring);
  ASSERT_TRUE(m.needs_goal(p.stuck_period_s + 1.0, at, false, &view.coarse));
  const MapperDecision d = m.decide(view, at, p.stuck_period_s + 1.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  ASSERT_FALSE(d.waypoints_m.empty());
  const Eigen::Vector2d away = d.waypoints_m.front() - Eigen::Vector2d(at.x_m, at.y_m);
  EXPECT_NEAR(away.norm(), p.backoff_m, 1e-9);
  EXPECT_GT(away.y(), 0.9 * p.backoff_m);  // nearly straight up, off the wall below
}

}  // namespace
}  // namespace centibots::mapping
