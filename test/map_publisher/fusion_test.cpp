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

/// box_scan from (x, y) with a robot's body, a disc, in the way of the beams that meet it.
ScanMessage scan_with_robot(std::uint32_t seq, double x, double y, const Eigen::Vector2d& body, double radius) {
  ScanMessage s = testing::box_scan(1, seq, x, y, 4.0);
  for (std::size_t i = 0; i < s.ranges_mm.size(); ++i) {
    const double a = s.angle_min_rad + static_cast<double>(i) * s.angle_increment_rad;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const Eigen::Vector2d m = Eigen::Vector2d(x, y) - body;
    const double b = m.dot(d), k = m.squaredNorm() - radius * radius;
    if (b >= 0.0 || b * b - k < 0.0) continue;
    const double t = -b - std::sqrt(b * b - k);
    s.ranges_mm[i] = std::min<std::uint16_t>(s.ranges_mm[i], static_cast<std::uint16_t>(std::lround(t * 1000.0)));
  }
  return s;
}

TEST(Fusion, GroundARobotStoodOnIsFreeWhateverTheLasersSawOfItsBody) {
  // An explorer (radius 0.14 m) waits at (3, 2) while a mapper scans the room from three
  // places: its outline becomes a little wall. Its status says where it stands.
  const Eigen::Vector2d body(3.0, 2.0);
  const double radius = 0.14;
  LogOddsMap map = room_map();
  for (std::uint32_t k = 0; k < 3; ++k) ASSERT_TRUE(map.fuse(scan_with_robot(k, 1.0, 1.5 + 0.5 * k, body, radius)));
  const auto occupied_near_body = [&](const OccupancyGrid& g) {
    int n = 0;
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        const Eigen::Vector2d c = g.origin_m() + Eigen::Vector2d((x + 0.5) * 0.1, (y + 0.5) * 0.1);
        if ((c - body).norm() < radius + 0.1 && g.is_occupied({x, y})) ++n;
      }
    }
    return n;
  };
  ASSERT_GT(occupied_near_body(map.to_grid()), 0);
  EXPECT_GT(map.mark_stood_on(body, radius + 0.05), 0U);
  OccupancyGrid g = map.to_grid();
  EXPECT_EQ(occupied_near_body(g), 0);
  EXPECT_TRUE(g.is_free(g.cell_at(body)));
  EXPECT_TRUE(g.is_occupied(g.cell_at({4.01, 2.0})));  // the east wall is still there
  // Fused scans do not bring the body back: a stood-on cell stays free.
  ASSERT_TRUE(map.fuse(scan_with_robot(9, 1.0, 2.0, body, radius)));
  EXPECT_EQ(occupied_near_body(map.to_grid()), 0);
  // A robot touching the east wall clears nothing of it: the wall cells' centres lie half a
  // cell behind its surface, just outside radius plus half a cell.
  EXPECT_GE(map.mark_stood_on({4.0 - radius - 1e-3, 2.0}, radius + 0.05), 1U);
  g = map.to_grid();
  for (double y = 1.5; y <= 2.5; y += 0.1) EXPECT_TRUE(g.is_occupied(g.cell_at({4.05, y}))) << y;
  EXPECT_EQ(map.mark_stood_on(body, radius + 0.05), 0U);  // nothing new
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
