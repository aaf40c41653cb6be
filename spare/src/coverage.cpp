#include "centibots/spare/coverage.hpp"

#include <cmath>
#include <cstdlib>
#include <deque>
#include <opencv2/imgproc.hpp>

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

// Distance (cells) from each cell to the nearest cell where `mask` is 0.
cv::Mat distance_to_zero(const OccupancyGrid& g, const std::vector<std::uint8_t>& mask) {
  cv::Mat m(g.height(), g.width(), CV_8U);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      m.at<std::uint8_t>(y, x) = mask[g.index(CellIndex{x, y})] != 0 ? 255 : 0;
    }
  }
  cv::Mat d;
  cv::distanceTransform(m, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return d;
}

// Cells a robot of radius r cells can cover: flood the centre space (clearance >= r) from the
// nearest such cell to `start`, then grow it by r within free space.
std::vector<std::uint8_t> robot_reach(const OccupancyGrid& g, CellIndex start, double r) {
  std::vector<std::uint8_t> free(g.cell_count(), 0);
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = g.is_free(g.cell_of_index(i)) ? 1 : 0;
  const cv::Mat clearance = distance_to_zero(g, free);
  const auto fits = [&](CellIndex c) { return g.in_bounds(c) && clearance.at<float>(c.y, c.x) >= r; };
  std::vector<std::uint8_t> centre(g.cell_count(), 0);
  // Walk free space from the start to the first cell the robot fits on.
  std::deque<CellIndex> q{start};
  std::vector<std::uint8_t> walked(g.cell_count(), 0);
  walked[g.index(start)] = 1;
  std::optional<CellIndex> seed;
  while (!q.empty() && !seed) {
    const CellIndex c = q.front();
    q.pop_front();
    if (fits(c)) seed = c;
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                              CellIndex{c.x, c.y - 1}}) {
      if (g.is_free(n) && walked[g.index(n)] == 0) {
        walked[g.index(n)] = 1;
        q.push_back(n);
      }
    }
  }
  if (!seed) return centre;
  std::vector<CellIndex> stack{*seed};
  centre[g.index(*seed)] = 1;
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                              CellIndex{c.x, c.y - 1}}) {
      if (fits(n) && centre[g.index(n)] == 0) {
        centre[g.index(n)] = 1;
        stack.push_back(n);
      }
    }
  }
  // Body cells: free cells within r of a centre cell (distance to the nearest centre cell).
  std::vector<std::uint8_t> not_centre(centre.size());
  for (std::size_t i = 0; i < centre.size(); ++i) not_centre[i] = centre[i] != 0 ? 0 : 1;
  const cv::Mat to_centre = distance_to_zero(g, not_centre);
  std::vector<std::uint8_t> reach(g.cell_count(), 0);
  for (std::size_t i = 0; i < reach.size(); ++i) {
    const CellIndex c = g.cell_of_index(i);
    reach[i] = (free[i] != 0 && to_centre.at<float>(c.y, c.x) <= r + 0.5) ? 1 : 0;
  }
  return reach;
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
                         const std::optional<Eigen::Vector2d>& start_m, double robot_radius_m) {
  Coverage out;
  out.seen.assign(g.cell_count(), 0);
  if (viewpoints.empty() && !start_m) return out;
  const CellIndex start = g.cell_at(start_m ? *start_m : viewpoints.front());
  const std::vector<std::uint8_t> reach = robot_radius_m > 0 && g.is_free(start)
                                              ? robot_reach(g, start, robot_radius_m / g.resolution_m())
                                              : component_of(g, start);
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
