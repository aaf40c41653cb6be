#include "centibots/robot/path_planner.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <algorithm>

namespace centibots::robot {

PathPlanner::PathPlanner(OccupancyGrid inflated, double snap_radius_m)
    : grid_(std::move(inflated)),
      snap_cells_(static_cast<int>(std::ceil(snap_radius_m / grid_.resolution_m()))) {}

std::optional<CellIndex> PathPlanner::snap(CellIndex c) const {
  if (grid_.is_free(c)) return c;
  std::optional<CellIndex> best;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -snap_cells_; dy <= snap_cells_; ++dy) {
    for (int dx = -snap_cells_; dx <= snap_cells_; ++dx) {
      const CellIndex n{c.x + dx, c.y + dy};
      const int d2 = dx * dx + dy * dy;
      if (d2 < best_d2 && d2 <= snap_cells_ * snap_cells_ && grid_.is_free(n)) {
        best = n;
        best_d2 = d2;
      }
    }
  }
  return best;
}

bool PathPlanner::line_of_sight(CellIndex a, CellIndex b) const {
  // Supercover-ish walk: sample the segment at quarter-cell steps.
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(dx), std::abs(dy)) * 4.0));
  for (int i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(i) / steps;
    const CellIndex c{static_cast<int>(std::floor(a.x + 0.5 + t * dx)),
                      static_cast<int>(std::floor(a.y + 0.5 + t * dy))};
    if (!grid_.is_free(c)) return false;
  }
  return true;
}

Expected<PlannedPath, PlanError> PathPlanner::plan(const Eigen::Vector2d& start_m,
                                                   const Eigen::Vector2d& goal_m,
                                                   const PlanStop& stop) const {
  ++plans_;
  auto r = search(start_m, goal_m, stop);
  if (!r) ++failures_;
  return r;
}

Expected<PlannedPath, PlanError> PathPlanner::search(const Eigen::Vector2d& start_m,
                                                     const Eigen::Vector2d& goal_m,
                                                     const PlanStop& stop) const {
  const auto s = snap(grid_.cell_at(start_m));
  if (!s) return unexpected(PlanError{PlanErrorCode::kStartBlocked, "start cell blocked"});
  const auto g = snap(grid_.cell_at(goal_m));
  if (!g) return unexpected(PlanError{PlanErrorCode::kGoalBlocked, "goal cell blocked"});
  // Scratch reused across plans, valid where stamp == generation (no clearing per plan).
  const auto n = grid_.cell_count();
  if (cost_.size() != n) {
    cost_.assign(n, 0.0F);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
  }
  ++generation_;
  const std::uint32_t open_stamp = 2 * generation_;
  const std::uint32_t closed_stamp = 2 * generation_ + 1;
  auto& cost = cost_;
  auto& parent = parent_;
  const auto seen = [&](std::size_t i) { return stamp_[i] >= open_stamp; };
  const auto h = [&](CellIndex c) {
    const double ax = std::abs(c.x - g->x);
    const double ay = std::abs(c.y - g->y);
    // A hair above octile breaks ties toward the goal (far fewer expansions in open rooms).
    return (std::max(ax, ay) + (M_SQRT2 - 1.0) * std::min(ax, ay)) * (1.0 + 1e-3);
  };
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto si = static_cast<std::int32_t>(grid_.index(*s));
  const auto gi = static_cast<std::int32_t>(grid_.index(*g));
  cost[static_cast<std::size_t>(si)] = 0.0F;
  parent[static_cast<std::size_t>(si)] = -1;
  stamp_[static_cast<std::size_t>(si)] = open_stamp;
  open.emplace(h(*s), si);
  std::size_t expanded = 0;
  bool found = false;
  while (!open.empty()) {
    const auto i = open.top().second;
    open.pop();
    const auto ui = static_cast<std::size_t>(i);
    if (stamp_[ui] == closed_stamp) continue;
    stamp_[ui] = closed_stamp;
    if (i == gi) {
      found = true;
      break;
    }
    if ((++expanded & 4095U) == 0) {
      if (stop.cancel && stop.cancel())
        return unexpected(PlanError{PlanErrorCode::kCancelled, "planning cancelled"});
      if (stop.deadline && std::chrono::steady_clock::now() > *stop.deadline)
        return unexpected(PlanError{PlanErrorCode::kDeadline, "planning deadline passed"});
    }
    const CellIndex c = grid_.cell_of_index(ui);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const CellIndex nb{c.x + dx, c.y + dy};
        if (!grid_.is_free(nb)) continue;
        // No corner cutting: a diagonal step needs both side cells free.
        if (dx != 0 && dy != 0 &&
            (!grid_.is_free({c.x + dx, c.y}) || !grid_.is_free({c.x, c.y + dy})))
          continue;
        const auto ni = grid_.index(nb);
        const float step = (dx != 0 && dy != 0) ? static_cast<float>(M_SQRT2) : 1.0F;
        const float nc = cost[ui] + step;
        if (stamp_[ni] == closed_stamp) continue;
        if (!seen(ni) || nc < cost[ni]) {
          stamp_[ni] = open_stamp;
          cost[ni] = nc;
          parent[ni] = i;
          open.emplace(nc + h(nb), static_cast<std::int32_t>(ni));
        }
      }
    }
  }
  if (!found) return unexpected(PlanError{PlanErrorCode::kNoPath, "goal not reachable"});
  std::vector<CellIndex> cells;
  for (std::int32_t i = gi; i != -1; i = parent[static_cast<std::size_t>(i)])
    cells.push_back(grid_.cell_of_index(static_cast<std::size_t>(i)));
  std::reverse(cells.begin(), cells.end());
  PlannedPath out;
  out.length_m = cost[static_cast<std::size_t>(gi)] * grid_.resolution_m();
  for (const auto& c : cells) out.cells_m.push_back(grid_.cell_center(c));
  // String pulling: from each anchor, jump to the farthest cell still in line of sight.
  std::size_t anchor = 0;
  while (anchor + 1 < cells.size()) {
    // Forward greedy: extend while the anchor still sees the next cell (linear in length).
    std::size_t next = anchor + 1;
    while (next + 1 < cells.size() && line_of_sight(cells[anchor], cells[next + 1])) ++next;
    out.waypoints_m.push_back(grid_.cell_center(cells[next]));
    anchor = next;
  }
  if (out.waypoints_m.empty()) out.waypoints_m.push_back(grid_.cell_center(cells.back()));
  return out;
}

}  // namespace centibots::robot
