#include "centibots/mapping/frontier.hpp"

#include <limits>

namespace centibots::mapping {

namespace {
bool is_frontier_cell(const OccupancyGrid& g, CellIndex c) {
  if (!g.is_free(c)) return false;
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    if (g.is_unknown({c.x + kDx[k], c.y + kDy[k]})) return true;
  }
  return false;
}
}  // namespace

std::vector<Frontier> find_frontiers(const OccupancyGrid& grid, int min_size) {
  const std::size_t n = grid.cell_count();
  std::vector<std::uint8_t> is_f(n, 0), seen(n, 0);
  for (std::size_t i = 0; i < n; ++i) is_f[i] = is_frontier_cell(grid, grid.cell_of_index(i)) ? 1 : 0;
  std::vector<Frontier> out;
  std::vector<CellIndex> stack;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_f[i] || seen[i]) continue;
    Frontier f;
    seen[i] = 1;
    stack.assign(1, grid.cell_of_index(i));
    while (!stack.empty()) {
      const CellIndex c = stack.back();
      stack.pop_back();
      f.cells.push_back(c);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const CellIndex m{c.x + dx, c.y + dy};
          if (!grid.in_bounds(m)) continue;
          const std::size_t j = grid.index(m);
          if (is_f[j] && !seen[j]) {
            seen[j] = 1;
            stack.push_back(m);
          }
        }
      }
    }
    f.size = static_cast<int>(f.cells.size());
    if (f.size < min_size) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const CellIndex& c : f.cells) sum += grid.cell_center(c);
    f.centroid_m = sum / f.size;
    double best = std::numeric_limits<double>::infinity();
    for (const CellIndex& c : f.cells) {
      const double d = (grid.cell_center(c) - f.centroid_m).squaredNorm();
      if (d < best) {
        best = d;
        f.goal_cell = c;
      }
    }
    f.goal_m = grid.cell_center(f.goal_cell);
    out.push_back(std::move(f));
  }
  return out;
}

OccupancyGrid downsample(const OccupancyGrid& grid, int factor) {
  if (factor <= 1) return grid;
  const int w = (grid.width() + factor - 1) / factor;
  const int h = (grid.height() + factor - 1) / factor;
  OccupancyGrid out(w, h, grid.resolution_m() * factor, grid.origin_m());
  out.set_origin_yaw_rad(grid.origin_yaw_rad());
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      int free = 0, unknown = 0;
      bool occupied = false;
      for (int y = cy * factor; y < std::min(grid.height(), (cy + 1) * factor) && !occupied; ++y) {
        for (int x = cx * factor; x < std::min(grid.width(), (cx + 1) * factor); ++x) {
          const CellIndex c{x, y};
          if (grid.is_occupied(c)) {
            occupied = true;
            break;
          }
          if (grid.is_free(c)) ++free; else ++unknown;
        }
      }
      out.set({cx, cy}, occupied         ? OccupancyGrid::kOccupied
                        : free > unknown ? OccupancyGrid::kFree
                                         : OccupancyGrid::kUnknown);
    }
  }
  return out;
}

}  // namespace centibots::mapping
