#include <gtest/gtest.h>

#include "centibots/mapping/exploration.hpp"

namespace centibots::mapping {
namespace {

// Two 6 x 5 m rooms joined by a 1.2 m door, 0.1 m cells, walls 0.2 m thick.
OccupancyGrid two_rooms() {
  OccupancyGrid g(130, 56, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int y = 3; y < 53; ++y) {
    for (int x = 3; x < 127; ++x) {
      if (x >= 64 && x < 66 && !(y >= 22 && y < 34)) continue;  // middle wall with a door
      g.set({x, y}, OccupancyGrid::kFree);
    }
  }
  return g;
}

TEST(Exploration, TwoMappersMapTwoRoomsAndStop) {
  ExplorationParams p;
  p.mapper_count = 2;
  p.time_limit_s = 600.0;
  int snapshots = 0;
  p.snapshot_period_s = 20.0;
  p.on_snapshot = [&](double, const OccupancyGrid&) { ++snapshots; };
  const auto r = run_exploration(two_rooms(), p);
  ASSERT_TRUE(r) << r.error();
  EXPECT_TRUE(r->complete);
  EXPECT_LT(r->time_s, p.time_limit_s);
  EXPECT_GT(r->quality.mapped_fraction, 0.95);
  EXPECT_LT(r->quality.wrong_fraction, 0.02);
  EXPECT_GT(snapshots, 0);
}

TEST(Exploration, NoisyOdometryStillMapsMostOfIt) {
  ExplorationParams p;
  p.mapper_count = 2;
  p.time_limit_s = 600.0;
  p.odometry_sigma_per_m = 0.005;
  const auto r = run_exploration(two_rooms(), p);
  ASSERT_TRUE(r) << r.error();
  EXPECT_GT(r->quality.mapped_fraction, 0.8);
}

}  // namespace
}  // namespace centibots::mapping
