#include "centibots/robot/make_way.hpp"

#include <cmath>
#include <algorithm>
#include <limits>

namespace centibots::robot {

double distance_to_way(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& way) {
  if (way.empty()) return std::numeric_limits<double>::infinity();
  double best = (p - way.front()).norm();
  for (std::size_t i = 1; i < way.size(); ++i) {
    const Eigen::Vector2d a = way[i - 1], ab = way[i] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

std::vector<Eigen::Vector2d> way_ahead(const std::vector<Eigen::Vector2d>* path, const Eigen::Vector2d& here_m,
                                       const MakeWayParams& params) {
  std::vector<Eigen::Vector2d> way{here_m};
  if (path == nullptr || path->empty()) return way;
  // From the cell nearest the robot: the part of the path already driven is behind it.
  std::size_t from = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path->size(); ++i) {
    const double d = ((*path)[i] - here_m).squaredNorm();
    if (d < nearest) nearest = d, from = i;
  }
  double travelled = 0.0, next_mark = 1.0;
  Eigen::Vector2d last = here_m;
  for (std::size_t i = from; i < path->size(); ++i) {
    const Eigen::Vector2d& c = (*path)[i];
    travelled += (c - last).norm();
    last = c;
    if (travelled >= next_mark) {
      way.push_back(c);
      next_mark += 1.0;
    }
    if (travelled >= params.way_ahead_m || way.size() >= params.max_points) return way;
  }
  if ((last - way.back()).norm() > 1e-6) way.push_back(last);  // the goal is nearer than way_ahead_m
  return way;
}

std::optional<Eigen::Vector2d> spot_off_way(const PathPlanner& planner, const Eigen::Vector2d& here_m,
                                            const std::vector<Eigen::Vector2d>& way, const MakeWayParams& params) {
  const auto& grid = planner.grid();
  const auto start = planner.free_cell_near(here_m);
  if (!start) return std::nullopt;
  const CellIndex from = *start;
  const double res = grid.resolution_m();
  const int r = static_cast<int>(std::ceil(params.max_move_m / res));
  // Off a wall costs as much as a metre more of driving: parked against one, the robot
  // leaves the corridor free for the next one too.
  constexpr double kOffWallCost = 1.0;
  // The cheap tests first, on every cell in reach; the line of sight (a walk along the
  // segment) only for the best candidates, in order of cost.
  // A cell farther than the clearance (and a margin for rounding) outside the box around the
  // way is clear of it without measuring.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& q : way) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double reach_m = params.clearance_m + 1e-6;
  const auto near_way = [&](const Eigen::Vector2d& p) {
    if (p.x() < lo.x() - reach_m || p.x() > hi.x() + reach_m || p.y() < lo.y() - reach_m || p.y() > hi.y() + reach_m)
      return false;
    return distance_to_way(p, way) < params.clearance_m;
  };
  std::vector<std::pair<double, CellIndex>> candidates;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy > r * r) continue;
      const CellIndex c{from.x + dx, from.y + dy};
      if (!grid.in_bounds(c) || !grid.is_free(c)) continue;
      if (near_way(grid.cell_center(c))) continue;
      candidates.emplace_back(std::hypot(dx, dy) * res + (planner.against_wall(c) ? 0.0 : kOffWallCost), c);
    }
  }
  // In order of cost, ties in the order found (a stable sort's order), from a heap: the first
  // few are all it usually takes.
  std::vector<std::pair<double, std::size_t>> order(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) order[i] = {candidates[i].first, i};
  const auto after = [](const auto& a, const auto& b) { return b < a; };
  std::make_heap(order.begin(), order.end(), after);
  for (auto end = order.end(); end != order.begin(); --end) {
    std::pop_heap(order.begin(), end, after);
    const CellIndex c = candidates[(end - 1)->second].second;
    if (planner.line_of_sight(from, c)) return grid.cell_center(c);
  }
  return std::nullopt;
}

}  // namespace centibots::robot
