#pragma once
// Grids and worlds built in code for the world-model tests.
#include <memory>

#include "centibots/common/occupancy_grid.hpp"
#include "centibots/world/world.hpp"

namespace centibots::world::test {

/// A w x h cell room (free inside) with a one-cell occupied border; origin at (0, 0).
inline OccupancyGrid box_grid(int w, int h, double res = 0.05) {
  OccupancyGrid g(w, h, res, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  for (int x = 0; x < w; ++x) {
    g.set({x, 0}, OccupancyGrid::kOccupied);
    g.set({x, h - 1}, OccupancyGrid::kOccupied);
  }
  for (int y = 0; y < h; ++y) {
    g.set({0, y}, OccupancyGrid::kOccupied);
    g.set({w - 1, y}, OccupancyGrid::kOccupied);
  }
  return g;
}

/// A vertical wall of occupied cells at column x from row y0 to y1 (inclusive).
inline void add_wall_x(OccupancyGrid& g, int x, int y0, int y1) {
  for (int y = y0; y <= y1; ++y) g.set({x, y}, OccupancyGrid::kOccupied);
}

inline WorldConfig quiet_config() {
  WorldConfig c;
  c.ooi.enabled = false;
  return c;
}

inline std::unique_ptr<World> make_world(OccupancyGrid g, WorldConfig c = quiet_config(),
                                         std::uint64_t seed = 1) {
  auto w = World::create({std::move(g), std::move(c), seed});
  if (!w) throw std::runtime_error(w.error().message);
  return std::move(w).value();
}

/// True when no pair of robots overlaps (allowing a rounding slack).
inline bool no_robot_overlap(World& w, const std::vector<double>& radius) {
  const auto snap = w.snapshot();
  for (std::size_t i = 0; i < snap.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < snap.robots.size(); ++j) {
      const double d = (snap.robots[i].pose.position() - snap.robots[j].pose.position()).norm();
      if (d < radius[i] + radius[j] - 1e-9) return false;
    }
  }
  return true;
}

/// Brute force: does a disc overlap any blocked cell of the grid (or leave the grid)?
inline bool disc_hits_any_cell(const OccupancyGrid& g, const Eigen::Vector2d& p, double r) {
  const double res = g.resolution_m();
  if (p.x() - r < g.origin_m().x() || p.y() - r < g.origin_m().y() ||
      p.x() + r > g.origin_m().x() + g.width() * res ||
      p.y() + r > g.origin_m().y() + g.height() * res) {
    return true;
  }
  const CellIndex lo = g.cell_at(p - Eigen::Vector2d(r + res, r + res));
  const CellIndex hi = g.cell_at(p + Eigen::Vector2d(r + res, r + res));
  for (int y = std::max(0, lo.y); y <= std::min(g.height() - 1, hi.y); ++y) {
    for (int x = std::max(0, lo.x); x <= std::min(g.width() - 1, hi.x); ++x) {
      if (g.is_free({x, y})) continue;
      const double x0 = g.origin_m().x() + x * res;
      const double y0 = g.origin_m().y() + y * res;
      const double dx = std::max({x0 - p.x(), 0.0, p.x() - x0 - res});
      const double dy = std::max({y0 - p.y(), 0.0, p.y() - y0 - res});
      if (dx * dx + dy * dy < r * r - 1e-12) return true;
    }
  }
  return false;
}

}  // namespace centibots::world::test
