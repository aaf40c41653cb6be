#pragma once
// Small maps for the SPARE tests.
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/common/office_generator.hpp"

namespace centibots::spare::test {

/// A walled box of w x h metres at 0.1 m, free inside.
inline OccupancyGrid box(double w_m, double h_m, double res = 0.1) {
  const int w = static_cast<int>(w_m / res) + 2;
  const int h = static_cast<int>(h_m / res) + 2;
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

/// Fills the cells whose centres lie in [x0, x1) x [y0, y1) (metres).
inline void fill(OccupancyGrid& g, double x0, double y0, double x1, double y1, std::int8_t v) {
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Eigen::Vector2d c = g.cell_center({x, y});
      if (c.x() >= x0 && c.x() < x1 && c.y() >= y0 && c.y() < y1) g.set({x, y}, v);
    }
  }
}

/// Two rooms joined by a door, one with a pillar (a loop in the skeleton).
inline OccupancyGrid two_rooms() {
  OccupancyGrid g = box(16.0, 8.0);
  fill(g, 8.0, 0.0, 8.2, 8.2, OccupancyGrid::kOccupied);  // dividing wall
  fill(g, 7.9, 3.5, 8.3, 4.5, OccupancyGrid::kFree);      // 1 m door
  fill(g, 3.0, 3.0, 4.0, 4.0, OccupancyGrid::kOccupied);  // pillar
  fill(g, 12.0, 6.0, 15.0, 8.2, OccupancyGrid::kUnknown); // unmapped corner
  return g;
}

inline OccupancyGrid office(std::uint64_t seed, double w = 30.0, double h = 20.0) {
  OfficeGeneratorConfig c;
  c.seed = seed;
  c.width_m = w;
  c.height_m = h;
  return generate_office(c).grid;
}

}  // namespace centibots::spare::test
