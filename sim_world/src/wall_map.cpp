#include "centibots/world/wall_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

#include "centibots/common/distance_transform.hpp"

namespace centibots::world {

WallMap::WallMap(const OccupancyGrid& grid)
    : grid_(grid),
      padded_width_(static_cast<std::size_t>(grid.width()) + 2),
      blocked_(padded_width_ * (static_cast<std::size_t>(grid.height()) + 2), 1),
      diagonal_m_(grid.resolution_m() * M_SQRT2) {
  const int w = grid_.width();
  const int h = grid_.height();
  for (int y = 0; y < h; ++y) {
    std::uint8_t* row = &blocked_[padded_index({0, y})];
    for (int x = 0; x < w; ++x) row[x] = grid_.is_free({x, y}) ? 0 : 1;
  }
  // Clearance to the nearest blocked cell, the border ring one cell outside the grid included.
  const int pw = w + 2;
  const std::vector<float> dist = euclidean_distance_transform(
      pw, h + 2, std::vector<std::uint8_t>(blocked_.begin(), blocked_.end()));
  blocks_x_ = (w + kBlock - 1) / kBlock;
  const int blocks_y = (h + kBlock - 1) / kBlock;
  const auto block_count = static_cast<std::size_t>(blocks_x_) * static_cast<std::size_t>(blocks_y);
  center_clearance_mm_.assign(block_count * kBlock * kBlock, 0);
  const double mm_per_cell = grid_.resolution_m() * 1000.0;
  for (int y = 0; y < h; ++y) {
    const float* row = &dist[static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(pw) + 1];
    for (int x = 0; x < w; ++x) {
      const double mm = std::floor(static_cast<double>(row[x]) * mm_per_cell);
      center_clearance_mm_[clearance_index({x, y})] =
          static_cast<std::uint16_t>(std::min(mm, 65535.0));
    }
  }
  block_clearance_mm_.assign(block_count, 65535);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto& b = block_clearance_mm_[block_of({x, y})];
      b = std::min(b, center_clearance_mm_[clearance_index({x, y})]);
    }
  }
}

double WallMap::center_clearance_m(CellIndex c) const {
  if (!grid_.in_bounds(c)) return 0.0;
  return 1e-3 * static_cast<double>(center_clearance_mm_[clearance_index(c)]);
}

namespace {
/// Squared distance from p to the square of cell (x, y).
double square_distance2(const Eigen::Vector2d& p, const Eigen::Vector2d& origin, double res, int x,
                        int y) {
  const double x0 = origin.x() + x * res;
  const double y0 = origin.y() + y * res;
  const double dx = std::max({x0 - p.x(), 0.0, p.x() - (x0 + res)});
  const double dy = std::max({y0 - p.y(), 0.0, p.y() - (y0 + res)});
  return dx * dx + dy * dy;
}
}  // namespace

bool WallMap::disc_overlaps_wall_near(const Eigen::Vector2d& p, double r, CellIndex c,
                                      CellIndex* hint) const {
  const double res = grid_.resolution_m();
  if (hint && blocked(*hint) &&
      square_distance2(p, grid_.origin_m(), res, hint->x, hint->y) < r * r) {
    return true;
  }
  // One lookup: 0 for a blocked cell; otherwise any blocked square is at least (centre
  // distance - half diagonal of both cells) away.
  const double clearance = 1e-3 * static_cast<double>(center_clearance_mm_[clearance_index(c)]);
  if (clearance - res * M_SQRT2 >= r) return false;
  if (clearance == 0.0) return true;
  const CellIndex lo = grid_.cell_at(p - Eigen::Vector2d(r, r));
  const CellIndex hi = grid_.cell_at(p + Eigen::Vector2d(r, r));
  const Eigen::Vector2d& o = grid_.origin_m();
  const double r2 = r * r;
  for (int y = lo.y; y <= hi.y; ++y) {
    const double y0 = o.y() + y * res;
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - (y0 + res)});
    const double dy2 = dy * dy;
    if (dy2 >= r2) continue;
    const bool row_inside = y >= 0 && y < grid_.height();
    for (int x = lo.x; x <= hi.x; ++x) {
      const bool is_blocked =
          !row_inside || x < 0 || x >= grid_.width() || blocked_[padded_index({x, y})] != 0;
      if (!is_blocked) continue;
      const double x0 = o.x() + x * res;
      const double dx = std::max({x0 - p.x(), 0.0, p.x() - (x0 + res)});
      if (dx * dx + dy2 < r2) {
        if (hint) *hint = {x, y};
        return true;
      }
    }
  }
  return false;
}

template <class Visit>
void WallMap::traverse(const Eigen::Vector2d& a, const Eigen::Vector2d& b, CellIndex a_cell,
                       Visit&& visit) const {
  const double res = grid_.resolution_m();
  const Eigen::Vector2d delta = b - a;
  const double len = delta.norm();
  CellIndex c = a_cell;
  if (!visit(c, 0.0) || len <= 0.0) return;
  const Eigen::Vector2d d = delta / len;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_x = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0);
  const int step_y = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  const Eigen::Vector2d& o = grid_.origin_m();
  double t_max_x = kInf;
  double t_max_y = kInf;
  if (step_x != 0) t_max_x = (o.x() + (c.x + (step_x > 0 ? 1 : 0)) * res - a.x()) / d.x();
  if (step_y != 0) t_max_y = (o.y() + (c.y + (step_y > 0 ? 1 : 0)) * res - a.y()) / d.y();
  const double t_delta_x = step_x != 0 ? res / std::abs(d.x()) : kInf;
  const double t_delta_y = step_y != 0 ? res / std::abs(d.y()) : kInf;
  while (true) {
    double t = 0.0;
    if (t_max_x < t_max_y) {
      t = t_max_x;
      if (t > len) return;
      c.x += step_x;
      t_max_x += t_delta_x;
    } else {
      t = t_max_y;
      if (t > len) return;
      c.y += step_y;
      t_max_y += t_delta_y;
    }
    if (!visit(c, std::max(t, 0.0))) return;
  }
}

double WallMap::cast_ray(const Eigen::Vector2d& origin, double angle, double max_range) const {
  return cast_ray(origin, Eigen::Vector2d(std::cos(angle), std::sin(angle)), max_range);
}

inline bool WallMap::ray_step(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                              double max_range, double& t) const {
  // Jump through open space using the clearance map (any point of a cell is at least
  // clearance - res*sqrt(2) from every blocked square), then walk the last cells exactly
  // with the grid traversal, a few cells at a time.
  constexpr int kWalkCells = 16;
  // cast_ray reads a cell's own clearance when its block bound allows less than this jump.
  constexpr double kCellLookupBelowM = 1.0;
  if (!(t < max_range)) {
    t = max_range;
    return true;
  }
  const double res = grid_.resolution_m();
  const Eigen::Vector2d p = origin + t * dir;
  CellIndex c;
  if (!cell_on_grid(p, c)) return true;
  // The block bound is one cached lookup but only as large as the block's closest cell;
  // short of a long jump, the cell's own clearance (often much larger along a room or a
  // corridor) saves most of the small steps a ray otherwise takes beside a wall.
  double safe = block_bound_m(c);
  if (safe <= kCellLookupBelowM) {
    safe = std::max(safe, 1e-3 * static_cast<double>(center_clearance_mm_[clearance_index(c)]) -
                              diagonal_m_);
  }
  if (safe > 2.0 * res) {
    t += safe;
    return false;
  }
  const double len = std::min(max_range - t, kWalkCells * res);
  double hit = -1.0;
  traverse(p, p + len * dir, c, [&](CellIndex cell, double s) {
    if (!blocked_near_grid(cell)) return true;
    hit = s;
    return false;
  });
  if (hit >= 0.0) {
    t = std::min(t + hit, max_range);
    return true;
  }
  t += len;
  return false;
}

inline void WallMap::prefetch_ray_step(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                       double t) const {
  CellIndex c;
  if (!cell_on_grid(origin + t * dir, c)) return;
  __builtin_prefetch(&center_clearance_mm_[clearance_index(c)]);
  __builtin_prefetch(&blocked_[padded_index(c)]);
}

double WallMap::cast_ray(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                         double max_range) const {
  double t = 0.0;
  while (!ray_step(origin, dir, max_range, t)) {
  }
  return t;
}

void WallMap::cast_rays(const Eigen::Vector2d& origin, std::span<const Eigen::Vector2d> dirs,
                        double max_range, std::span<double> ranges) const {
  // Rays in flight at once: enough to overlap many misses, few enough that the prefetched
  // lines are still in L1 when their step runs.
  constexpr std::size_t kBatch = 16;
  if (ranges.size() != dirs.size()) {
    throw std::invalid_argument("cast_rays: " + std::to_string(dirs.size()) + " directions but " +
                                std::to_string(ranges.size()) + " ranges");
  }
  for (std::size_t first = 0; first < dirs.size(); first += kBatch) {
    const std::size_t n = std::min(kBatch, dirs.size() - first);
    std::array<double, kBatch> t{};
    std::array<std::size_t, kBatch> live{};  // rays of the batch still going, by offset
    for (std::size_t k = 0; k < n; ++k) live[k] = k;
    std::size_t live_count = n;
    while (live_count > 0) {
      for (std::size_t k = 0; k < live_count; ++k) {
        prefetch_ray_step(origin, dirs[first + live[k]], t[live[k]]);
      }
      std::size_t kept = 0;
      for (std::size_t k = 0; k < live_count; ++k) {
        const std::size_t r = live[k];
        if (ray_step(origin, dirs[first + r], max_range, t[r])) {
          ranges[first + r] = t[r];
        } else {
          live[kept++] = r;
        }
      }
      live_count = kept;
    }
  }
}

bool WallMap::line_of_sight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  bool clear = true;
  traverse(a, b, [&](CellIndex c, double) {
    if (blocked(c)) clear = false;
    return clear;
  });
  return clear;
}

int WallMap::walls_crossed(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int cap) const {
  int walls = 0;
  bool inside = false;
  traverse(a, b, [&](CellIndex c, double) {
    const bool now = blocked(c);
    if (now && !inside) ++walls;
    inside = now;
    return walls <= cap;
  });
  return walls;
}

std::vector<std::uint8_t> WallMap::reachable_cells(const Eigen::Vector2d& start,
                                                   double clearance_m) const {
  const double res = grid_.resolution_m();
  const auto clear = [&](CellIndex c) {
    return !blocked(c) && center_clearance_m(c) - res * M_SQRT1_2 >= clearance_m;
  };
  const CellIndex s = grid_.cell_at(start);
  if (!clear(s)) return {};
  std::vector<std::uint8_t> seen(grid_.cell_count(), 0);
  std::deque<CellIndex> queue{s};
  seen[grid_.index(s)] = 1;
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y},
                              CellIndex{c.x, c.y + 1}, CellIndex{c.x, c.y - 1}}) {
      if (!grid_.in_bounds(n) || seen[grid_.index(n)] || !clear(n)) continue;
      seen[grid_.index(n)] = 1;
      queue.push_back(n);
    }
  }
  return seen;
}

}  // namespace centibots::world
