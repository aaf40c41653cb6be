#include "centibots/spare/coverage.hpp"

#include <cmath>
#include <cstdlib>

namespace centibots::spare {
namespace {

std::vector<std::uint8_t> component_of(const OccupancyGrid& g, CellIndex start) {
  std::vector<std::uint8_t> in(g.cell_count(), 0);
  if (!g.is_free(start)) return in;
  std::vector<CellIndex> stack{start};
  in[g.index(start)] = 1;
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                              CellIndex{c.x, c.y - 1}}) {
      if (g.is_free(n) && in[g.index(n)] == 0) {
        in[g.index(n)] = 1;
        stack.push_back(n);
      }
    }
  }
  return in;
}

// Bresenham from c towards (c + d), stopping at the first cell that is not free or out of
// range; marks the free cells passed.
void cast(const OccupancyGrid& g, CellIndex c, int dx, int dy, double range2, std::vector<std::uint8_t>& seen) {
  const int sx = dx > 0 ? 1 : -1;
  const int sy = dy > 0 ? 1 : -1;
  const int ax = std::abs(dx);
  const int ay = std::abs(dy);
  int x = 0;
  int y = 0;
  int err = ax - ay;
  while (true) {
    const CellIndex p{c.x + x, c.y + y};
    if (static_cast<double>(x * x + y * y) > range2 || !g.is_free(p)) return;
    seen[g.index(p)] = 1;
    if (x == dx && y == dy) return;
    const int e2 = 2 * err;
    if (e2 > -ay) {
      err -= ay;
      x += sx;
    }
    if (e2 < ax) {
      err += ax;
      y += sy;
    }
  }
}

}  // namespace

Coverage camera_coverage(const OccupancyGrid& g, const std::vector<Eigen::Vector2d>& viewpoints, double range_m,
                         const std::optional<Eigen::Vector2d>& start_m) {
  Coverage out;
  out.seen.assign(g.cell_count(), 0);
  if (viewpoints.empty() && !start_m) return out;
  const std::vector<std::uint8_t> reach = component_of(g, g.cell_at(start_m ? *start_m : viewpoints.front()));
  const int r = static_cast<int>(std::ceil(range_m / g.resolution_m()));
  const double range2 = (range_m / g.resolution_m()) * (range_m / g.resolution_m());
  for (const Eigen::Vector2d& p : viewpoints) {
    const CellIndex c = g.cell_at(p);
    if (!g.is_free(c)) continue;
    for (int i = -r; i <= r; ++i) {
      cast(g, c, i, r, range2, out.seen);
      cast(g, c, i, -r, range2, out.seen);
      cast(g, c, r, i, range2, out.seen);
      cast(g, c, -r, i, range2, out.seen);
    }
  }
  for (std::size_t i = 0; i < reach.size(); ++i) {
    if (reach[i] == 0) {
      out.seen[i] = 0;
      continue;
    }
    ++out.reachable_cells;
    out.seen_cells += out.seen[i];
  }
  return out;
}

}  // namespace centibots::spare
