// A frontier a closer teammate is on its way to is not followed (issue 6, session 8). With
// Burgard et al.'s (2005) discount alone, a claimed frontier is merely worth less, and the
// best of a list of such scores is still chosen: near the end of ipa_office_a, six mappers
// drove in a convoy, 30 m and more, behind the one that had claimed the last frontier.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "centibots/mapping/mapper.hpp"

namespace centibots::mapping {
namespace {

/// A dead-end corridor along x at 0.1 m, free from x = 0.2 m to 20 m (1.2 m wide, walled)
/// and unknown beyond: one frontier, at x = 20 m.
OccupancyGrid dead_end() {
  OccupancyGrid g(230, 14, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int x = 2; x < 229; ++x)
    for (int y = 1; y < 13; ++y)
      g.set({x, y}, x < 200 ? OccupancyGrid::kFree : OccupancyGrid::kUnknown);
  return g;
}

struct DeadEnd : ::testing::Test {
  MapperParams p = [] {
    MapperParams q;
    q.yield_to_closer_claims = true;
    return q;
  }();
  PlanningView view = build_planning_view(dead_end(), p);
  const MapperPose near_end{18.0, 0.7, 0.0};
  const MapperPose far_from_it{3.0, 0.7, 0.0};
};

TEST_F(DeadEnd, AMapperDoesNotFollowACloserTeammateToItsFrontier) {
  ASSERT_EQ(view.frontiers.size(), 1u);
  MapperBehaviour claimer(1, p), alone(2, p), follower(3, p);
  const MapperDecision c = claimer.decide(view, near_end, 0.0, {});
  ASSERT_EQ(c.status, MapperStatus::kExploring);
  ASSERT_TRUE(c.claim);
  EXPECT_GT(c.claim->cost_m, 1.0);
  EXPECT_LT(c.claim->cost_m, 5.0);
  // Alone, the far mapper must go: nobody else will.
  EXPECT_EQ(alone.decide(view, far_from_it, 0.0, {}).status, MapperStatus::kExploring);
  // Told that a teammate 2 m from the frontier is going there, it stays put: nothing is left
  // for it there that pays for 15 m of travel. It claims nothing, and mapping is not over.
  const MapperDecision f = follower.decide(view, far_from_it, 0.0, {*c.claim});
  EXPECT_EQ(f.status, MapperStatus::kWaiting);
  EXPECT_EQ(follower.status(), MapperStatus::kWaiting);
  EXPECT_TRUE(f.waypoints_m.empty());
  EXPECT_FALSE(f.claim);
  EXPECT_FALSE(follower.goal());
  // It chooses again at its next re-plan; the claim gone (the teammate reached the frontier
  // or gave it up), it goes itself.
  EXPECT_FALSE(follower.needs_goal(1.0, far_from_it, false, &view.coarse));
  ASSERT_TRUE(follower.needs_goal(p.replan_period_s, far_from_it, false, &view.coarse));
  EXPECT_EQ(follower.decide(view, far_from_it, p.replan_period_s, {}).status,
            MapperStatus::kExploring);
}

TEST_F(DeadEnd, AMapperCloserThanTheClaimerTakesTheFrontierOver) {
  MapperBehaviour far_claimer(1, p), closer(2, p);
  const MapperDecision c = far_claimer.decide(view, far_from_it, 0.0, {});
  ASSERT_TRUE(c.claim);
  const MapperDecision d = closer.decide(view, near_end, 0.0, {*c.claim});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  ASSERT_TRUE(d.claim);
  EXPECT_GT(d.goal_m.x(), 19.0);
  // ... and the far claimer, hearing it, stops following.
  EXPECT_EQ(far_claimer.decide(view, {4.0, 0.7, 0.0}, 1.0, {*d.claim}).status,
            MapperStatus::kWaiting);
}

TEST(FrontierClaim, AClaimWithoutACostKeepsTheFrontierTheClaimers) {
  const auto c = nlohmann::json::parse(R"({"robot": 4, "goal_x_m": 1.5, "goal_y_m": 2.0,
                                           "stamp_s": 3.0})")
                     .get<FrontierClaim>();
  EXPECT_EQ(c.robot, 4u);
  EXPECT_DOUBLE_EQ(c.goal_x_m, 1.5);
  EXPECT_DOUBLE_EQ(c.cost_m, 0.0);
}

}  // namespace
}  // namespace centibots::mapping
