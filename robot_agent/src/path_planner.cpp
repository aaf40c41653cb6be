#include "centibots/robot/path_planner.hpp"

#include <cmath>
#include <limits>
#include <algorithm>

namespace centibots::robot {

PathPlanner::PathPlanner(OccupancyGrid inflated, double snap_radius_m)
    : grid_(std::move(inflated)),
      snap_cells_(static_cast<int>(std::ceil(snap_radius_m / grid_.resolution_m()))),
      stride_(grid_.width() + 2),
      free_(static_cast<std::size_t>(stride_) * static_cast<std::size_t>(grid_.height() + 2), 0) {
  // A* looks up every neighbour of every expanded cell: a flat mask with a blocked border
  // replaces the bounds check and value test of OccupancyGrid::is_free (the twin spends most
  // of its time here, issue 5's >= 50x real time).
  for (int y = 0; y < grid_.height(); ++y)
    for (int x = 0; x < grid_.width(); ++x) free_[padded({x, y})] = grid_.is_free({x, y}) ? 1 : 0;
}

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

std::optional<Eigen::Vector2d> PathPlanner::wall_side_spot(const Eigen::Vector2d& p_m,
                                                           double max_shift_m) const {
  const auto from = snap(grid_.cell_at(p_m));
  if (!from) return std::nullopt;
  const int r = static_cast<int>(std::ceil(max_shift_m / grid_.resolution_m()));
  std::optional<CellIndex> best;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 > r * r || d2 >= best_d2) continue;
      const CellIndex c{from->x + dx, from->y + dy};
      if (!against_wall(c) || !line_of_sight(*from, c)) continue;
      best = c;
      best_d2 = d2;
    }
  }
  if (!best) return std::nullopt;
  return grid_.cell_center(*best);
}

bool PathPlanner::line_of_sight(CellIndex a, CellIndex b) const { return sight(a, b, false); }

bool PathPlanner::sight(CellIndex a, CellIndex b, bool with_obstacles) const {
  // Supercover-ish walk: sample the segment at quarter-cell steps.
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(dx), std::abs(dy)) * 4.0));
  for (int i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(i) / steps;
    const CellIndex c{static_cast<int>(std::floor(a.x + 0.5 + t * dx)),
                      static_cast<int>(std::floor(a.y + 0.5 + t * dy))};
    if (!grid_.in_bounds(c)) return false;
    const auto k = padded(c);
    if (free_[k] == 0 || (with_obstacles && blocked_[k] == generation_)) return false;
  }
  return true;
}

Expected<PlannedPath, PlanError> PathPlanner::plan(const Eigen::Vector2d& start_m,
                                                   const Eigen::Vector2d& goal_m,
                                                   const PlanStop& stop) const {
  return plan(start_m, goal_m, {}, stop);
}

Expected<PlannedPath, PlanError> PathPlanner::plan(const Eigen::Vector2d& start_m,
                                                   const Eigen::Vector2d& goal_m,
                                                   const std::vector<PlanObstacle>& avoid,
                                                   const PlanStop& stop) const {
  ++plans_;
  auto r = search(start_m, goal_m, avoid, stop);
  if (!r) ++failures_;
  return r;
}

Expected<PlannedPath, PlanError> PathPlanner::search(const Eigen::Vector2d& start_m,
                                                     const Eigen::Vector2d& goal_m,
                                                     const std::vector<PlanObstacle>& avoid,
                                                     const PlanStop& stop) const {
  const auto s = snap(grid_.cell_at(start_m));
  if (!s) return unexpected(PlanError{PlanErrorCode::kStartBlocked, "start cell blocked"});
  const auto g = snap(grid_.cell_at(goal_m));
  if (!g) return unexpected(PlanError{PlanErrorCode::kGoalBlocked, "goal cell blocked"});
  // Scratch reused across plans, valid where stamp == generation (no clearing per plan).
  const auto n = free_.size();
  if (cost_.size() != n) {
    cost_.assign(n, 0);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    blocked_.assign(n, 0);
  }
  ++generation_;
  // This plan's obstacles: cells under each disc are impassable for this search only.
  for (const auto& o : avoid) {
    if ((o.center_m - start_m).norm() <= o.radius_m || (o.center_m - goal_m).norm() <= o.radius_m) continue;
    const CellIndex c = grid_.cell_at(o.center_m);
    const int r = static_cast<int>(std::ceil(o.radius_m / grid_.resolution_m()));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const CellIndex k{c.x + dx, c.y + dy};
        if (dx * dx + dy * dy > r * r || !grid_.in_bounds(k)) continue;
        blocked_[padded(k)] = generation_;
      }
  }
  const std::uint32_t open_stamp = 2 * generation_;
  const std::uint32_t closed_stamp = 2 * generation_ + 1;
  auto& cost = cost_;
  auto& parent = parent_;
  const std::uint8_t* free = free_.data();
  const bool any_blocked = !avoid.empty();
  // Integer octile costs (a straight step 10, a diagonal 14: sqrt(2) within 1 %) so the open
  // list can be a bucket queue (Dial's algorithm): O(1) per push and pop where a binary heap
  // paid a cache-missing log n. The twin spends most of its time here (issue 5: >= 50x).
  constexpr std::int32_t kStraight = 10, kDiagonal = 14;
  const auto h = [&](CellIndex c) {
    const std::int32_t ax = std::abs(c.x - g->x);
    const std::int32_t ay = std::abs(c.y - g->y);
    return kStraight * std::max(ax, ay) + (kDiagonal - kStraight) * std::min(ax, ay);
  };
  // Neighbour offsets in the padded mask; diagonals need both side cells free (no corner
  // cutting): side_a / side_b are the two orthogonal offsets of each diagonal.
  const auto w = static_cast<std::ptrdiff_t>(stride_);
  struct Step {
    std::ptrdiff_t offset, side_a, side_b;
    std::int32_t length;
    int dx, dy;
  };
  const Step steps[8] = {{1, 0, 0, kStraight, 1, 0},        {-1, 0, 0, kStraight, -1, 0},
                         {w, 0, 0, kStraight, 0, 1},        {-w, 0, 0, kStraight, 0, -1},
                         {w + 1, 1, w, kDiagonal, 1, 1},    {w - 1, -1, w, kDiagonal, -1, 1},
                         {-w + 1, 1, -w, kDiagonal, 1, -1}, {-w - 1, -1, -w, kDiagonal, -1, -1}};
  // The heuristic is consistent, so f never decreases along a pop sequence and a child's f
  // exceeds its parent's by at most 2 * kDiagonal: a ring of that many buckets holds every
  // open f. Within a bucket, last in first out: among equal f, the newest (deepest) cell
  // goes first, which breaks ties toward the goal.
  constexpr std::size_t kRing = 2 * kDiagonal + 1;
  auto& ring = buckets_;
  if (ring.size() != kRing) ring.assign(kRing, {});
  for (auto& b : ring) b.clear();
  const auto si = static_cast<std::int32_t>(padded(*s));
  const auto gi = static_cast<std::int32_t>(padded(*g));
  cost[static_cast<std::size_t>(si)] = 0;
  parent[static_cast<std::size_t>(si)] = -1;
  stamp_[static_cast<std::size_t>(si)] = open_stamp;
  std::int32_t f_now = h(*s);
  ring[static_cast<std::size_t>(f_now) % kRing].push_back(si);
  std::size_t open_count = 1;
  std::size_t expanded = 0;
  bool found = false;
  while (open_count > 0) {
    auto& bucket = ring[static_cast<std::size_t>(f_now) % kRing];
    if (bucket.empty()) {
      ++f_now;
      continue;
    }
    const auto i = bucket.back();
    bucket.pop_back();
    --open_count;
    const auto ui = static_cast<std::size_t>(i);
    if (stamp_[ui] == closed_stamp) continue;
    const CellIndex c = unpadded(ui);
    if (cost[ui] + h(c) != f_now) continue;  // a stale entry: the cell was re-pushed cheaper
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
    for (const Step& st : steps) {
      const auto ni = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(ui) + st.offset);
      if (free[ni] == 0 || (any_blocked && blocked_[ni] == generation_)) continue;
      if (st.side_a != 0 && (free[ui + static_cast<std::size_t>(st.side_a)] == 0 ||
                             free[ui + static_cast<std::size_t>(st.side_b)] == 0))
        continue;
      if (stamp_[ni] == closed_stamp) continue;
      const std::int32_t nc = cost[ui] + st.length;
      if (stamp_[ni] != open_stamp || nc < cost[ni]) {
        stamp_[ni] = open_stamp;
        cost[ni] = nc;
        parent[ni] = i;
        const std::int32_t f = nc + h({c.x + st.dx, c.y + st.dy});
        ring[static_cast<std::size_t>(f) % kRing].push_back(static_cast<std::int32_t>(ni));
        ++open_count;
      }
    }
  }
  if (!found) return unexpected(PlanError{PlanErrorCode::kNoPath, "goal not reachable"});
  std::vector<CellIndex> cells;
  for (std::int32_t i = gi; i != -1; i = parent[static_cast<std::size_t>(i)])
    cells.push_back(unpadded(static_cast<std::size_t>(i)));
  std::reverse(cells.begin(), cells.end());
  PlannedPath out;
  out.length_m = cost[static_cast<std::size_t>(gi)] / static_cast<double>(kStraight) * grid_.resolution_m();
  for (const auto& c : cells) out.cells_m.push_back(grid_.cell_center(c));
  // String pulling: from each anchor, jump to the farthest cell still in line of sight.
  std::size_t anchor = 0;
  while (anchor + 1 < cells.size()) {
    // Forward greedy: extend while the anchor still sees the next cell.
    std::size_t next = anchor + 1;
    while (next + 1 < cells.size() && sight(cells[anchor], cells[next + 1], any_blocked)) ++next;
    out.waypoints_m.push_back(grid_.cell_center(cells[next]));
    anchor = next;
  }
  if (out.waypoints_m.empty()) out.waypoints_m.push_back(grid_.cell_center(cells.back()));
  return out;
}

}  // namespace centibots::robot
