// Mappers working as a team (issue 6, session 8): a teammate's body is not a wall (its beams
// are dropped before fusion), and a goal one mapper reached is not driven to by the others.
// Six mappers on the office took longer than four: bodies fused as walls sealed a mapper in
// behind a door and decayed through unknown into frontiers the team kept chasing, and each
// mapper visited every unresolvable frontier the others had already stood at.
#include <gtest/gtest.h>

#include <cmath>

#include "centibots/mapping/exploration.hpp"
#include "centibots/mapping/log_odds_map.hpp"
#include "centibots/mapping/mapper.hpp"
#include "centibots/mapping/teammate_mask.hpp"
#include "test_grids.hpp"
#include "test_scans.hpp"

namespace centibots::mapping {
namespace {

TEST(TeammateMask, DropsTheBeamsEndingOnATeammateOnly) {
  // 9 beams fanned over 90 degrees from the origin, all 3 m long; a teammate (radius 0.25 m)
  // stands 3.2 m out along the middle beam, 0.2 m behind where it ends.
  const double inc = M_PI / 16.0;
  std::vector<float> ranges(9, 3.0f);
  const std::vector<Eigen::Vector2d> teammates{{3.2, 0.0}};
  const std::size_t masked =
      mask_teammates(ranges, Eigen::Vector2d::Zero(), 0.0, -4 * inc, inc, teammates, 0.4);
  EXPECT_EQ(masked, 1u);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    EXPECT_EQ(ranges[i], i == 4 ? 0.0f : 3.0f) << "beam " << i;
  }
  EXPECT_EQ(mask_teammates(ranges, Eigen::Vector2d::Zero(), 0.0, -4 * inc, inc, {}, 0.4), 0u);
}

TEST(TeammateMask, AMaskedBeamIsFusedAsNothing) {
  LogOddsMap map(60, 60, 0.1, Eigen::Vector2d(-1.0, -1.0));
  ScanMessage s = testing::box_scan(1, 0, 2.0, 2.0, 4.0);
  // Beam 180 looks along +x (angle_min -pi, 360 beams) at the east wall, 2 m away.
  ASSERT_NEAR(s.angle_min_rad + 180 * s.angle_increment_rad, 0.0, 1e-9);
  for (int k = 175; k <= 185; ++k) s.ranges_mm[k] = ScanMessage::kNoReadingMm;
  ASSERT_TRUE(map.fuse(s));
  const OccupancyGrid g = map.to_grid();
  EXPECT_TRUE(g.is_unknown(g.cell_at({3.5, 2.0})));  // no beam crossed it
  EXPECT_TRUE(g.is_unknown(g.cell_at({4.01, 2.0})));  // nor ended there
  EXPECT_TRUE(g.is_free(g.cell_at({2.05, 2.05})));  // range 0 is no wall at the robot itself
  EXPECT_TRUE(g.is_occupied(g.cell_at({2.0, 4.01})));  // the other beams fused as usual
}

TEST(MapperTeamwork, AGoalATeammateReachedIsNotChosen) {
  MapperParams p;
  p.planning_resolution_m = 0.1;
  const PlanningView view = build_planning_view(testing::corridor(), p);
  const MapperPose at{5.0, 0.7, 0.0};
  MapperBehaviour first(1, p), second(2, p), alone(3, p);
  const MapperDecision d = first.decide(view, at, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  const MapperPose there{d.goal_m.x(), d.goal_m.y(), 0.0};
  ASSERT_TRUE(first.needs_goal(1.0, there, true, &view.coarse));
  const std::vector<Eigen::Vector2d> reached = first.take_reached();
  ASSERT_EQ(reached.size(), 1u);
  EXPECT_TRUE(first.take_reached().empty());  // handed out once
  for (const auto& g : reached) second.teammate_reached(g);
  // From where the first started, a mapper not told goes to that same spot; one told goes
  // elsewhere.
  EXPECT_LT((alone.decide(view, at, 2.0, {}).goal_m - d.goal_m).norm(), p.blacklist_radius_m);
  const MapperDecision other = second.decide(view, at, 2.0, {});
  ASSERT_EQ(other.status, MapperStatus::kExploring);
  EXPECT_GE((other.goal_m - d.goal_m).norm(), p.blacklist_radius_m);
}

TEST(MapperTeamwork, EveryFrontierReachedByTheTeamEndsEveryMapper) {
  // The corridor's two unresolvable ends: one mapper stands at each; both then end, neither
  // drives to the other's end to find out.
  MapperParams p;
  p.planning_resolution_m = 0.1;
  const PlanningView view = build_planning_view(testing::corridor(), p);
  MapperBehaviour a(1, p), b(2, p);
  MapperPose pa{3.0, 0.7, 0.0}, pb{7.0, 0.7, 0.0};
  double t = 0.0;
  for (int round = 0; round < 20; ++round) {
    t += 1.0;
    for (auto [m, pose] : {std::pair{&a, &pa}, std::pair{&b, &pb}}) {
      if (m->status() != MapperStatus::kExploring) continue;
      const MapperDecision d = m->decide(view, *pose, t, {});
      if (d.status != MapperStatus::kExploring) continue;
      *pose = {d.goal_m.x(), d.goal_m.y(), 0.0};
      ASSERT_TRUE(m->needs_goal(t + 0.5, *pose, true, &view.coarse));
    }
    for (const auto& g : a.take_reached()) b.teammate_reached(g);
    for (const auto& g : b.take_reached()) a.teammate_reached(g);
    if (a.status() != MapperStatus::kExploring && b.status() != MapperStatus::kExploring) break;
  }
  EXPECT_EQ(a.status(), MapperStatus::kNoFrontier);
  EXPECT_EQ(b.status(), MapperStatus::kNoFrontier);
  EXPECT_LT(pa.x_m, 5.0);  // each stayed at its own end
  EXPECT_GT(pb.x_m, 5.0);
}

}  // namespace
}  // namespace centibots::mapping
