// wall_distance_m: the distance to the nearest non-free cell square (the border outside the
// map is a wall too), exact up to the search window, 0 inside a wall, and never changing
// faster than the point moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "centibots/common/wall_distance.hpp"

namespace centibots {
namespace {

/// A w x h grid at `res` with random occupied and unknown cells, origin off zero.
OccupancyGrid random_grid(std::mt19937& rng, int w, int h, double res, double wall_density) {
  OccupancyGrid g(w, h, res, Eigen::Vector2d(-1.3, 0.7), OccupancyGrid::kFree);
  std::bernoulli_distribution wall(wall_density);
  std::bernoulli_distribution unknown(0.3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (wall(rng)) g.set({x, y}, unknown(rng) ? OccupancyGrid::kUnknown : OccupancyGrid::kOccupied);
  return g;
}

/// The definition: over every non-free cell and the ring of cells just outside the grid
/// (nothing farther out can be nearer), the distance to the square's nearest point.
double brute_force(const OccupancyGrid& g, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  const double res = g.resolution_m();
  for (int y = -1; y <= g.height(); ++y)
    for (int x = -1; x <= g.width(); ++x) {
      if (g.is_free({x, y})) continue;
      const Eigen::Vector2d lo = g.origin_m() + Eigen::Vector2d(x * res, y * res);
      const Eigen::Vector2d nearest(std::clamp(p.x(), lo.x(), lo.x() + res), std::clamp(p.y(), lo.y(), lo.y() + res));
      best = std::min(best, (p - nearest).norm());
    }
  return best;
}

Eigen::Vector2d random_point_in(std::mt19937& rng, const OccupancyGrid& g) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return g.origin_m() + Eigen::Vector2d(u(rng) * g.width(), u(rng) * g.height()) * g.resolution_m();
}

TEST(WallDistance, IsTheDistanceToTheNearestWallSquareCappedAtTheWindow) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 19), h = 1 + static_cast<int>(rng() % 13);
    const double res = trial % 2 == 0 ? 0.1 : 0.05;
    const OccupancyGrid g = random_grid(rng, w, h, res, trial % 3 == 0 ? 0.02 : 0.15);
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector2d p = random_point_in(rng, g);
      const double truth = brute_force(g, p);
      for (const int window : {0, 1, 2, 4, 8})
        EXPECT_NEAR(wall_distance_m(g, p, window), std::min(truth, window * res), 1e-12)
            << "trial " << trial << " point " << p.transpose() << " window " << window;
    }
  }
}

TEST(WallDistance, IsZeroInsideAWallAnUnknownCellAndOutsideTheMap) {
  OccupancyGrid g(10, 10, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  g.set({3, 4}, OccupancyGrid::kOccupied);
  g.set({6, 6}, OccupancyGrid::kUnknown);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> in_cell(-0.045, 0.045);  // around the centres below
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d d(in_cell(rng), in_cell(rng));
    EXPECT_EQ(wall_distance_m(g, g.cell_center({3, 4}) + d, 3), 0.0);
    EXPECT_EQ(wall_distance_m(g, g.cell_center({6, 6}) + d, 3), 0.0);
    EXPECT_EQ(wall_distance_m(g, g.cell_center({-5, 2}) + d, 3), 0.0);
    EXPECT_EQ(wall_distance_m(g, g.cell_center({4, 12}) + d, 3), 0.0);
  }
}

TEST(WallDistance, ChangesByAtMostHowFarThePointMoves) {
  // A distance to a set is 1-Lipschitz: one cell step changes it by at most one cell size.
  std::mt19937 rng(23);
  std::normal_distribution<double> step(0.0, 0.07);
  for (int trial = 0; trial < 10; ++trial) {
    const OccupancyGrid g = random_grid(rng, 24, 18, 0.1, 0.08);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector2d p = random_point_in(rng, g);
      const Eigen::Vector2d q = p + Eigen::Vector2d(step(rng), step(rng));
      EXPECT_LE(std::abs(wall_distance_m(g, p, 6) - wall_distance_m(g, q, 6)), (p - q).norm() + 1e-12);
      const CellIndex c = g.cell_at(p);
      for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x, c.y + 1}}) {
        const double d0 = wall_distance_m(g, g.cell_center(c), 6);
        const double d1 = wall_distance_m(g, g.cell_center(n), 6);
        EXPECT_LE(std::abs(d0 - d1), g.resolution_m() + 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace centibots
