#include <gtest/gtest.h>

#include "centibots/mapping/frontier.hpp"
#include "centibots/mapping/planner.hpp"

namespace centibots::mapping {
namespace {

// Known free square [0,10) x [0,10) in a 30 x 30 unknown grid, one wall column at x = 10
// for y < 5: the frontier is the rest of the square's border facing unknown.
OccupancyGrid partly_known() {
  OccupancyGrid g(30, 30, 0.1, Eigen::Vector2d::Zero());
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) g.set({x, y}, OccupancyGrid::kFree);
  for (int y = 0; y < 5; ++y) g.set({10, y}, OccupancyGrid::kOccupied);
  return g;
}

TEST(Frontier, FreeCellsNextToUnknownClusteredWithCentroid) {
  const OccupancyGrid g = partly_known();
  const auto fs = find_frontiers(g, 1);
  ASSERT_EQ(fs.size(), 1u);  // the top row and the open part of the right column touch
  const Frontier& f = fs[0];
  for (const CellIndex& c : f.cells) {
    EXPECT_TRUE(g.is_free(c));
    EXPECT_TRUE(c.y == 9 || (c.x == 9 && c.y >= 5));
  }
  EXPECT_EQ(f.size, 10 + 4);  // top row 10 cells + x=9, y=5..8
  EXPECT_TRUE(g.is_free(f.goal_cell));
  EXPECT_GT(f.centroid_m.y(), 0.5);
}

TEST(Frontier, SeparateClustersAndMinimumSize) {
  OccupancyGrid g(40, 10, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int x = 1; x < 39; ++x) g.set({x, 5}, OccupancyGrid::kFree);  // a corridor
  g.set({0, 5}, OccupancyGrid::kUnknown);                            // open at both ends
  g.set({39, 5}, OccupancyGrid::kUnknown);
  g.set({20, 6}, OccupancyGrid::kUnknown);
  EXPECT_EQ(find_frontiers(g, 1).size(), 3u);
  EXPECT_EQ(find_frontiers(g, 2).size(), 0u);  // each is a single cell
}

TEST(Frontier, FullyKnownMapHasNone) {
  OccupancyGrid g(10, 10, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  EXPECT_TRUE(find_frontiers(g).empty());
}

TEST(Frontier, DownsampleKeepsWallsAndMajority) {
  const OccupancyGrid g = partly_known();
  const OccupancyGrid c = downsample(g, 2);
  EXPECT_EQ(c.width(), 15);
  EXPECT_DOUBLE_EQ(c.resolution_m(), 0.2);
  EXPECT_TRUE(c.is_free({0, 0}));
  EXPECT_TRUE(c.is_occupied({5, 0}));  // fine x = 10 wall
  EXPECT_TRUE(c.is_unknown({10, 10}));
}

TEST(Planner, AStarMatchesDijkstraAndAvoidsWalls) {
  OccupancyGrid g(20, 20, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  for (int y = 0; y < 15; ++y) g.set({10, y}, OccupancyGrid::kOccupied);
  const auto path = astar(g, {2, 2}, {17, 2});
  ASSERT_TRUE(path);
  for (const auto& p : *path) EXPECT_FALSE(g.is_occupied(g.cell_at(p)));
  double len = 0.0;
  for (std::size_t i = 1; i < path->size(); ++i) len += ((*path)[i] - (*path)[i - 1]).norm();
  const CostField f = cost_field(g, {2, 2});
  EXPECT_NEAR(len, f.at(g, {17, 2}), 1e-3);
  EXPECT_GT(len, 1.5);  // must detour around the wall's top
  g.set({10, 15}, OccupancyGrid::kOccupied);
  for (int y = 16; y < 20; ++y) g.set({10, y}, OccupancyGrid::kOccupied);
  EXPECT_FALSE(astar(g, {2, 2}, {17, 2}));
  EXPECT_FALSE(cost_field(g, {2, 2}).reachable(g, {17, 2}));
}

}  // namespace
}  // namespace centibots::mapping
