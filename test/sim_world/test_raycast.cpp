// Ray casting, line of sight and wall counting against brute-force references.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "centibots/world/wall_map.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

OccupancyGrid random_grid(Rng& rng) {
  OccupancyGrid g(60, 50, 0.1, Eigen::Vector2d(-1.0, 2.0), OccupancyGrid::kFree);
  std::bernoulli_distribution wall(0.08);
  for (std::size_t i = 0; i < g.cell_count(); ++i) {
    if (wall(rng)) g.data()[i] = OccupancyGrid::kOccupied;
  }
  return g;
}

/// Exact entry distance of a ray into an axis-aligned square (slab method), or +inf.
double ray_square(const Eigen::Vector2d& o, const Eigen::Vector2d& d, double x0, double y0,
                  double s) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    const double lo = k == 0 ? x0 : y0;
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < lo || o[k] > lo + s) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (lo - o[k]) / d[k];
    double b = (lo + s - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

/// Brute force: the nearest blocked square (or the grid's edge) along the ray.
double brute_ray(const OccupancyGrid& g, const Eigen::Vector2d& o, double angle, double max_r) {
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double best = max_r;
  const double s = g.resolution_m();
  for (int y = -1; y <= g.height(); ++y) {
    for (int x = -1; x <= g.width(); ++x) {
      const bool inside = x >= 0 && y >= 0 && x < g.width() && y < g.height();
      if (inside && g.is_free({x, y})) continue;
      best =
          std::min(best, ray_square(o, d, g.origin_m().x() + x * s, g.origin_m().y() + y * s, s));
    }
  }
  return best;
}

TEST(WorldRaycast, MatchesBruteForceOnRandomGrids) {
  Rng rng(42);
  for (int map = 0; map < 4; ++map) {
    const OccupancyGrid g = random_grid(rng);
    const WallMap walls(g);
    std::uniform_real_distribution<double> ux(-1.0, 5.0);
    std::uniform_real_distribution<double> uy(2.0, 7.0);
    std::uniform_real_distribution<double> ua(-M_PI, M_PI);
    for (int k = 0; k < 300; ++k) {
      const Eigen::Vector2d o(ux(rng), uy(rng));
      if (walls.blocked_at(o)) {
        EXPECT_EQ(walls.cast_ray(o, 0.3, 4.0), 0.0);
        continue;
      }
      const double a = ua(rng);
      EXPECT_NEAR(walls.cast_ray(o, a, 4.0), brute_ray(g, o, a, 4.0), 1e-9)
          << "origin " << o.transpose() << " angle " << a;
    }
  }
}

/// Brute force: every cell the segment a-b passes through, ordered along it (slab tests).
std::vector<bool> blocked_along(const OccupancyGrid& g, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  const double len = (b - a).norm();
  const Eigen::Vector2d d = (b - a) / len;
  const double s = g.resolution_m();
  std::vector<std::pair<double, bool>> hits;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const double t = ray_square(a, d, g.origin_m().x() + x * s, g.origin_m().y() + y * s, s);
      if (t <= len) hits.emplace_back(t, !g.is_free({x, y}));
    }
  }
  std::sort(hits.begin(), hits.end());
  std::vector<bool> out;
  for (const auto& h : hits) out.push_back(h.second);
  return out;
}

TEST(WorldRaycast, LineOfSightAndWallsMatchBruteForce) {
  Rng rng(7);
  const OccupancyGrid g = random_grid(rng);
  const WallMap walls(g);
  std::uniform_real_distribution<double> ux(-0.95, 4.95);
  std::uniform_real_distribution<double> uy(2.05, 6.95);
  int visible = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d a(ux(rng), uy(rng));
    const Eigen::Vector2d b(ux(rng), uy(rng));
    bool clear = true;
    int runs = 0;
    bool inside = false;
    for (const bool now : blocked_along(g, a, b)) {
      if (now) clear = false;
      if (now && !inside) ++runs;
      inside = now;
    }
    EXPECT_EQ(walls.line_of_sight(a, b), clear) << a.transpose() << " -> " << b.transpose();
    EXPECT_EQ(walls.walls_crossed(a, b), runs) << a.transpose() << " -> " << b.transpose();
    visible += clear ? 1 : 0;
  }
  EXPECT_GT(visible, 0);
}

TEST(WorldRaycast, ThickWallCountsOnce) {
  OccupancyGrid g = test::box_grid(100, 20, 0.1);
  for (int x = 40; x < 44; ++x) test::add_wall_x(g, x, 0, 19);  // 0.4 m thick
  test::add_wall_x(g, 70, 0, 19);
  const WallMap walls(g);
  EXPECT_EQ(walls.walls_crossed({1.0, 1.0}, {3.0, 1.0}), 0);
  EXPECT_EQ(walls.walls_crossed({1.0, 1.0}, {5.0, 1.0}), 1);
  EXPECT_EQ(walls.walls_crossed({1.0, 1.0}, {8.0, 1.0}), 2);
  EXPECT_FALSE(walls.line_of_sight({1.0, 1.0}, {5.0, 1.0}));
  EXPECT_TRUE(walls.line_of_sight({1.0, 1.0}, {3.9, 1.5}));
}

TEST(WorldRaycast, RaysCastTogetherEqualRaysCastOneByOne) {
  // cast_rays advances its rays in lock-step batches of 16; each must be the very value
  // cast_ray gives (bit for bit: laser scans and the fingerprints of runs depend on it),
  // whatever the batch split, on and off the grid, from inside walls, at any range.
  Rng rng(11);
  OccupancyGrid g(61, 53, 0.1, Eigen::Vector2d(-1.0, 2.0), OccupancyGrid::kFree);
  std::bernoulli_distribution wall(0.06);
  for (std::size_t i = 0; i < g.cell_count(); ++i) {
    if (wall(rng)) g.data()[i] = OccupancyGrid::kOccupied;
  }
  const WallMap walls(g);
  std::uniform_real_distribution<double> ux(-1.5, 5.5);
  std::uniform_real_distribution<double> uy(1.5, 7.8);
  std::uniform_real_distribution<double> ua(-M_PI, M_PI);
  for (const int beams : {1, 15, 16, 17, 181}) {
    for (const double range : {0.0, 0.3, 4.0, 100.0}) {
      for (int k = 0; k < 20; ++k) {
        const Eigen::Vector2d o(ux(rng), uy(rng));
        std::vector<Eigen::Vector2d> dirs(static_cast<std::size_t>(beams));
        for (auto& d : dirs) {
          const double a = ua(rng);
          d = {std::cos(a), std::sin(a)};
        }
        std::vector<double> together(dirs.size(), -1.0);
        walls.cast_rays(o, dirs, range, together);
        for (std::size_t i = 0; i < dirs.size(); ++i) {
          EXPECT_EQ(together[i], walls.cast_ray(o, dirs[i], range))
              << "origin " << o.transpose() << " beam " << i << " of " << beams;
        }
      }
    }
  }
  std::vector<Eigen::Vector2d> two(2, Eigen::Vector2d(1.0, 0.0));
  std::vector<double> one(1);
  EXPECT_THROW(walls.cast_rays({1.0, 3.0}, two, 4.0, one), std::invalid_argument);
}

TEST(WorldRaycast, CellClearanceIsTheDistanceToTheNearestBlockedCentre) {
  // The clearance map is stored block by block; a grid that is no multiple of the block
  // size checks the partial blocks along two edges.
  Rng rng(5);
  OccupancyGrid g(21, 13, 0.05, Eigen::Vector2d(0.0, 0.0), OccupancyGrid::kFree);
  std::bernoulli_distribution wall(0.1);
  for (std::size_t i = 0; i < g.cell_count(); ++i) {
    if (wall(rng)) g.data()[i] = OccupancyGrid::kOccupied;
  }
  const WallMap walls(g);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      double best = std::numeric_limits<double>::infinity();
      for (int by = -1; by <= g.height(); ++by) {
        for (int bx = -1; bx <= g.width(); ++bx) {
          const bool inside = bx >= 0 && by >= 0 && bx < g.width() && by < g.height();
          if (inside && g.is_free({bx, by})) continue;
          best = std::min(best, std::hypot(bx - x, by - y) * g.resolution_m());
        }
      }
      // Stored in whole millimetres, rounded down.
      EXPECT_NEAR(walls.center_clearance_m({x, y}), best, 1e-3 + 1e-9) << x << ", " << y;
      EXPECT_LE(walls.center_clearance_m({x, y}), best + 1e-9) << x << ", " << y;
    }
  }
}

}  // namespace
}  // namespace centibots::world
