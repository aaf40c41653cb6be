#include <gtest/gtest.h>

#include "centibots/mapping/log_odds_map.hpp"
#include "centibots/mapping/map_quality.hpp"
#include "test_scans.hpp"

namespace centibots::mapping {
namespace {

// A 4 m room inside a 6 m grid at 0.1 m: the room's walls lie on x=0/4, y=0/4 (shifted by
// the grid origin at -1 m).
LogOddsMap room_map() { return LogOddsMap(60, 60, 0.1, Eigen::Vector2d(-1.0, -1.0)); }

TEST(Fusion, FreeInsideOccupiedOnWallsUnknownBehind) {
  LogOddsMap map = room_map();
  for (std::uint32_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(map.fuse(testing::box_scan(1, k, 1.0 + 0.5 * k, 2.0, 4.0)));
  }
  const OccupancyGrid g = map.to_grid();
  EXPECT_TRUE(g.is_free(g.cell_at({2.0, 2.0})));
  EXPECT_TRUE(g.is_free(g.cell_at({0.5, 3.5})));
  EXPECT_TRUE(g.is_occupied(g.cell_at({4.01, 2.0})));   // east wall
  EXPECT_TRUE(g.is_occupied(g.cell_at({2.0, -0.01})));  // south wall (just below y = 0)
  EXPECT_TRUE(g.is_unknown(g.cell_at({4.6, 2.0})));     // behind the wall: never seen
  EXPECT_TRUE(g.is_unknown(g.cell_at({-0.7, -0.7})));
}

TEST(Fusion, RepeatedHitsAreClamped) {
  LogOddsMap map = room_map();
  for (std::uint32_t k = 0; k < 50; ++k) ASSERT_TRUE(map.fuse(testing::box_scan(1, k, 2.0, 2.0, 4.0)));
  const CellIndex wall = map.geometry().cell_at({4.01, 2.0});
  const CellIndex free = map.geometry().cell_at({2.5, 2.0});
  EXPECT_LE(map.log_odds(wall), map.params().clamp_max);
  EXPECT_GE(map.log_odds(free), map.params().clamp_min);
  EXPECT_FLOAT_EQ(map.log_odds(free), map.params().clamp_min);
}

TEST(Fusion, DuplicateScanIdIsFusedOnce) {
  LogOddsMap map = room_map();
  const ScanMessage s = testing::box_scan(3, 7, 2.0, 2.0, 4.0);
  ASSERT_EQ(*map.fuse(s), FuseResult::kFused);
  const float before = map.log_odds(map.geometry().cell_at({3.0, 2.0}));
  ASSERT_EQ(*map.fuse(s), FuseResult::kDuplicate);
  EXPECT_EQ(map.log_odds(map.geometry().cell_at({3.0, 2.0})), before);
  EXPECT_EQ(map.fused_count(), 1u);
}

TEST(Fusion, BadScanIsATypedError) {
  LogOddsMap map = room_map();
  ScanMessage s;
  auto r = map.fuse(s);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, MappingError::Kind::kBadScan);
}

TEST(Fusion, NoisyPosesStillGiveAMostlyRightMap) {
  // Poses jittered by a few centimetres and ~1 degree: the evidence of many scans outvotes
  // the smear, so the room is still mostly right against its ground truth.
  LogOddsMap map = room_map();
  std::uint32_t seq = 0;
  for (int i = 0; i < 40; ++i) {
    const double jx = 0.03 * std::sin(i * 1.7), jy = 0.03 * std::cos(i * 2.3);
    ScanMessage s = testing::box_scan(1, seq++, 1.0 + 0.05 * i + jx, 2.0 + jy, 4.0);
    s.x_m -= jx;  // the reported pose misses the jitter
    s.y_m -= jy;
    s.yaw_rad = 0.015 * std::sin(i * 0.9);
    ASSERT_TRUE(map.fuse(s));
  }
  OccupancyGrid truth(60, 60, 0.1, Eigen::Vector2d(-1.0, -1.0), OccupancyGrid::kOccupied);
  for (int y = 10; y < 50; ++y)
    for (int x = 10; x < 50; ++x) truth.set({x, y}, OccupancyGrid::kFree);
  auto q = evaluate_map(map.to_grid(), truth, {2.0, 2.0});
  ASSERT_TRUE(q);
  EXPECT_GT(q->mapped_fraction, 0.9);
  EXPECT_LT(q->wrong_fraction, 0.05);
}

TEST(MapQuality, PerfectMapScoresOneAndZero) {
  OccupancyGrid truth(20, 20, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int y = 2; y < 18; ++y)
    for (int x = 2; x < 18; ++x) truth.set({x, y}, OccupancyGrid::kFree);
  auto q = evaluate_map(truth, truth, {1.0, 1.0});
  ASSERT_TRUE(q);
  EXPECT_DOUBLE_EQ(q->mapped_fraction, 1.0);
  EXPECT_DOUBLE_EQ(q->wrong_fraction, 0.0);
  OccupancyGrid blank(20, 20, 0.1, Eigen::Vector2d::Zero());
  auto b = evaluate_map(blank, truth, {1.0, 1.0});
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->mapped_fraction, 0.0);
  EXPECT_FALSE(evaluate_map(truth, truth, {0.05, 0.05}));  // start on a wall
}

}  // namespace
}  // namespace centibots::mapping
