#include "centibots/robot/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "centibots/common/inflation.hpp"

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
  // square_free_[padded(x, y)]: the four cells (x, y) .. (x + 1, y + 1) all free.
  square_free_.assign(free_.size(), 0);
  for (int y = -1; y < grid_.height(); ++y)
    for (int x = -1; x < grid_.width(); ++x) {
      const std::size_t k = padded({x, y});
      square_free_[k] = free_[k] & free_[k + 1] & free_[k + static_cast<std::size_t>(stride_)] &
                        free_[k + static_cast<std::size_t>(stride_) + 1];
    }
  const std::size_t sw = static_cast<std::size_t>(stride_) + 1;
  const auto rows = static_cast<std::size_t>(grid_.height() + 2);
  blocked_sum_.assign(sw * (rows + 1), 0);
  for (std::size_t py = 0; py < rows; ++py)
    for (std::size_t px = 0; px < static_cast<std::size_t>(stride_); ++px)
      blocked_sum_[(py + 1) * sw + px + 1] = (free_[py * static_cast<std::size_t>(stride_) + px] == 0 ? 1 : 0) +
                                            blocked_sum_[py * sw + px + 1] + blocked_sum_[(py + 1) * sw + px] -
                                            blocked_sum_[py * sw + px];
  // Room: the exact distance transform of the inflated walls (unknown counts as wall), in
  // cells; a map without walls leaves it unbounded.
  room_.assign(free_.size(), 0.0F);
  const std::vector<float> room = obstacle_distance_m(grid_);
  const auto res = static_cast<float>(grid_.resolution_m());
  for (int y = 0; y < grid_.height(); ++y)
    for (int x = 0; x < grid_.width(); ++x)
      if (free_[padded({x, y})] != 0) room_[padded({x, y})] = std::min(room[grid_.index({x, y})] / res, 1e6F);
  free_reach_ = chebyshev_reach(free_);
  // A point passes segment_has_room's test of `cells` of room exactly when every centre
  // point_room_m takes the least over passes this one.
  const auto has_room = [&](double cells) {
    const double need_m = cells * grid_.resolution_m() - 1e-9;
    std::vector<std::uint8_t> passes(room_.size(), 0);
    for (std::size_t k = 0; k < room_.size(); ++k) passes[k] = room_[k] * grid_.resolution_m() < need_m ? 0 : 1;
    return passes;
  };
  room1_reach_ = chebyshev_reach(has_room(1.0));
  arc_reach_ = chebyshev_reach(has_room(kArcRoomCells));
}

PathPlanner::Reach PathPlanner::chebyshev_reach(const std::vector<std::uint8_t>& passes) const {
  // Two raster passes over the 8-neighbourhood, each step 1: the exact chessboard distance
  // (Rosenfeld and Pfaltz's sequential distance transform). The padded border fails.
  const int w = stride_;
  const int h = grid_.height() + 2;
  Reach reach(passes.size(), 0);
  constexpr std::uint16_t kFar = std::numeric_limits<std::uint16_t>::max() - 1;
  const auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t k = at(x, y);
      if (passes[k] == 0) continue;
      std::uint16_t v = kFar;
      if (x > 0) v = std::min(v, reach[at(x - 1, y)]);
      if (y > 0) {
        v = std::min(v, reach[at(x, y - 1)]);
        if (x > 0) v = std::min(v, reach[at(x - 1, y - 1)]);
        if (x + 1 < w) v = std::min(v, reach[at(x + 1, y - 1)]);
      }
      reach[k] = static_cast<std::uint16_t>(std::min<int>(v + 1, kFar));
    }
  for (int y = h - 1; y >= 0; --y)
    for (int x = w - 1; x >= 0; --x) {
      const std::size_t k = at(x, y);
      if (reach[k] == 0) continue;
      int v = reach[k];
      if (x + 1 < w) v = std::min(v, reach[at(x + 1, y)] + 1);
      if (y + 1 < h) {
        v = std::min(v, reach[at(x, y + 1)] + 1);
        if (x + 1 < w) v = std::min(v, reach[at(x + 1, y + 1)] + 1);
        if (x > 0) v = std::min(v, reach[at(x - 1, y + 1)] + 1);
      }
      reach[k] = static_cast<std::uint16_t>(v);
    }
  return reach;
}

int PathPlanner::samples_sure(double ux, double uy, double step, const Reach& reach, bool with_obstacles) const {
  // A sample at most k (a whole number of cells) from the centre (cx, cy) in x and in y
  // looks only at cells at most k from it (the centres around the sample, or the cell it lies
  // in): within k = reach - 1 (less a margin for rounding) every cell it looks at passes.
  // The samples the caller skips so would all have passed: the same answer, in one look-up
  // per run of them (the body of a robot in a corridor a metre wide: a few cells of reach).
  // (cx, cy): the centre nearest the first sample; any would do.
  if (!(ux > -0.5 && uy > -0.5 && ux < grid_.width() - 0.5 && uy < grid_.height() - 0.5)) return 0;
  const int cx = static_cast<int>(ux + 0.5);
  const int cy = static_cast<int>(uy + 0.5);
  const double rx = cx, ry = cy;
  int d = reach[padded({cx, cy})];
  if (with_obstacles)
    for (const Marked& o : marked_) d = std::min(d, std::max(std::abs(cx - o.x), std::abs(cy - o.y)) - o.r);
  const double slack = (d - 1) - std::max(std::abs(ux - rx), std::abs(uy - ry)) - 1e-6;
  if (slack < 0.0) return 0;
  constexpr int kMany = 1 << 20;
  return slack >= step * kMany ? kMany : 1 + static_cast<int>(slack / step);
}

double PathPlanner::point_room_m(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2d u = (p_m - grid_.origin_m()) / grid_.resolution_m() - Eigen::Vector2d(0.5, 0.5);
  // On a grid line (a cell centre's row or column, to rounding) only the centres on it.
  const auto first = [](double v) {
    const double r = std::round(v);
    return std::abs(v - r) < 1e-9 ? std::pair<int, int>{static_cast<int>(r), 0}
                                  : std::pair<int, int>{static_cast<int>(std::floor(v)), 1};
  };
  const auto [x0, nx] = first(u.x());
  const auto [y0, ny] = first(u.y());
  float least = std::numeric_limits<float>::infinity();
  for (int dy = 0; dy <= ny; ++dy)
    for (int dx = 0; dx <= nx; ++dx) {
      const CellIndex c{x0 + dx, y0 + dy};
      least = std::min(least, grid_.in_bounds(c) ? room_[padded(c)] : 0.0F);
    }
  return least * grid_.resolution_m();
}

bool PathPlanner::segment_has_room(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double room_cells,
                                   bool with_obstacles) const {
  const double need_m = room_cells * grid_.resolution_m() - 1e-9;
  const double res = grid_.resolution_m();
  // Quarter-cell steps, as body_clear's.
  const int steps = std::max(1, static_cast<int>(std::ceil(4.0 * (b - a).norm() / res)));
  const Reach* reach = room_cells == 1.0 ? &room1_reach_ : room_cells == kArcRoomCells ? &arc_reach_ : nullptr;
  const double step = (b - a).cwiseAbs().maxCoeff() / res / steps;  // cells per sample, in x or y
  for (int i = 0; i <= steps;) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
    if (reach != nullptr) {  // as point_room_m places the point among the cell centres
      const Eigen::Vector2d u = (p - grid_.origin_m()) / res - Eigen::Vector2d(0.5, 0.5);
      if (const int sure = samples_sure(u.x(), u.y(), step, *reach, with_obstacles); sure > 0) {
        if (sure > steps - i) break;
        i += sure;
        continue;
      }
    }
    if (point_room_m(p) < need_m) return false;
    if (with_obstacles) {
      const CellIndex c = grid_.cell_at(p);
      if (!grid_.in_bounds(c) || blocked_[padded(c)] == generation_) return false;
    }
    ++i;
  }
  return true;
}

std::optional<PathPlanner::Arc> PathPlanner::corner_arc(const Eigen::Vector2d& from, const Eigen::Vector2d& corner,
                                                       const Eigen::Vector2d& next, bool last, double above_m,
                                                       bool with_obstacles) const {
  const Eigen::Vector2d in = corner - from, leave = next - corner;
  const double l_in = in.norm(), l_out = leave.norm();
  if (l_in < 1e-6 || l_out < 1e-6) return Arc{};
  const double cross = in.x() * leave.y() - in.y() * leave.x();
  const double theta = std::abs(std::atan2(cross, in.dot(leave)));
  if (theta <= 0.5 * kArcStepRad || theta > 0.8 * M_PI) return std::nullopt;
  const Eigen::Vector2d u_in = in / l_in;
  // All of the incoming leg not yet drawn (the previous arc took its share), half of the
  // outgoing one (the next corner may take the other half), most of the last.
  const double room_out = last ? 0.8 * l_out : 0.5 * l_out;
  const double tan_half = std::tan(0.5 * theta);
  const double side = cross > 0.0 ? 1.0 : -1.0;  // a left turn's centre lies to the left
  Arc arc;
  for (double radius = kMaxArcRadiusM; radius >= kMinArcRadiusM && radius > above_m + 1e-9; radius *= 0.8) {
    const double t = radius * tan_half;
    if (t > l_in || t > room_out) continue;
    const Eigen::Vector2d a = corner - t * u_in;
    const Eigen::Vector2d centre = a + radius * Eigen::Vector2d(-u_in.y() * side, u_in.x() * side);
    // Chords at least 0.15 m long: more than the follower's tolerance apart.
    double step = kArcStepRad;
    if (2.0 * radius * std::sin(0.5 * step) < 0.15) step = 2.0 * std::asin(std::min(1.0, 0.075 / radius));
    const int n = std::max(1, static_cast<int>(std::ceil(theta / step)));
    arc.points.clear();
    const Eigen::Vector2d r0 = a - centre;
    for (int k = 0; k <= n; ++k) {
      const double phi = side * theta * k / n;
      const double c = std::cos(phi), s = std::sin(phi);
      arc.points.emplace_back(centre + Eigen::Vector2d(c * r0.x() - s * r0.y(), s * r0.x() + c * r0.y()));
    }
    bool ok = true;
    for (std::size_t k = 0; ok && k + 1 < arc.points.size(); ++k)
      ok = segment_has_room(arc.points[k], arc.points[k + 1], kArcRoomCells, with_obstacles);
    if (!ok) continue;
    arc.radius_m = radius;
    return arc;
  }
  arc.points.clear();
  return arc;
}

std::vector<Eigen::Vector2d> PathPlanner::round_corners(const Eigen::Vector2d& start_m,
                                                        const std::vector<Eigen::Vector2d>& wps,
                                                        bool with_obstacles) const {
  // A corner of turn theta becomes an arc of radius R tangent to both legs, starting
  // R tan(theta / 2) before the corner, drawn as chords of about kArcStepRad: the follower
  // takes those at the speed the turn-rate limit allows on R, where a sharp corner made it
  // brake to ~0.1 m/s (issue 5). The arc cuts inward by R (1 / cos(theta / 2) - 1), toward
  // the inner wall the string-pulled corner hugs, so the corner may first be moved outward
  // (where the legs to it stay safe) to make room for it.
  if (wps.size() < 2) return wps;
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(wps.size() + 1);
  pts.push_back(start_m);
  pts.insert(pts.end(), wps.begin(), wps.end());
  std::vector<Eigen::Vector2d> out;
  Eigen::Vector2d from = start_m;  // where the path drawn so far ends
  std::vector<Eigen::Vector2d> best;
  for (std::size_t j = 1; j + 1 < pts.size(); ++j) {
    const Eigen::Vector2d next = pts[j + 1];
    const bool last = j + 2 == pts.size();
    best.clear();
    double best_radius = 0.0;
    for (double push = 0.0; push <= kMaxCornerPushM + 1e-9 && best_radius < kEnoughArcRadiusM;
         push += grid_.resolution_m()) {
      Eigen::Vector2d corner = pts[j];
      if (push > 0.0) {
        const Eigen::Vector2d u_in = (pts[j] - from).normalized(), u_out = (next - pts[j]).normalized();
        const Eigen::Vector2d outward = u_in - u_out;  // away from the inner side
        if (outward.norm() < 1e-6) break;
        corner = pts[j] + push * outward.normalized();
        // The legs to a moved corner must be safe; unmoved, they are parts of legs string
        // pulling checked, as are the parts an arc leaves of either.
        if (!segment_has_room(from, corner, 1.0, with_obstacles) || !segment_has_room(corner, next, 1.0, with_obstacles))
          continue;
      }
      const auto arc = corner_arc(from, corner, next, last, best_radius, with_obstacles);
      if (!arc) break;  // no corner to round here
      if (!arc->points.empty()) {
        best = arc->points;
        best_radius = arc->radius_m;
      }
    }
    if (best.empty()) {
      out.push_back(pts[j]);
      from = pts[j];
    } else {
      out.insert(out.end(), best.begin(), best.end());
      from = best.back();
    }
  }
  out.push_back(pts.back());
  return out;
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

bool PathPlanner::line_of_sight(CellIndex a, CellIndex b) const {
  // Supercover-ish walk: sample the segment at quarter-cell steps.
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(dx), std::abs(dy)) * 4.0));
  for (int i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(i) / steps;
    const CellIndex c{static_cast<int>(std::floor(a.x + 0.5 + t * dx)),
                      static_cast<int>(std::floor(a.y + 0.5 + t * dy))};
    if (!grid_.in_bounds(c)) return false;
    if (free_[padded(c)] == 0) return false;
  }
  return true;
}

bool PathPlanner::all_free(int x0, int y0, int x1, int y1) const {
  // Padded coordinates are one more; the integral image one more again.
  const std::size_t sw = static_cast<std::size_t>(stride_) + 1;
  const auto at = [&](int px, int py) {
    return blocked_sum_[static_cast<std::size_t>(py) * sw + static_cast<std::size_t>(px)];
  };
  return at(x1 + 2, y1 + 2) - at(x0 + 1, y1 + 2) - at(x1 + 2, y0 + 1) + at(x0 + 1, y0 + 1) == 0;
}

bool PathPlanner::body_clear(CellIndex a, CellIndex b, bool with_obstacles) const {
  // Every cell the samples below look at lies in the rectangle spanned by a and b: when all of
  // it is free (and off the boxes around this plan's obstacles), so is the segment (the same
  // answer, in four look-ups: string pulling asks this for every longer segment from its
  // anchor, most of them along free corridors).
  const int rx0 = std::min(a.x, b.x), ry0 = std::min(a.y, b.y), rx1 = std::max(a.x, b.x), ry1 = std::max(a.y, b.y);
  if (all_free(rx0, ry0, rx1, ry1) &&
      (!with_obstacles || std::none_of(marked_.begin(), marked_.end(), [&](const Marked& o) {
        return o.x + o.r >= rx0 && o.x - o.r <= rx1 && o.y + o.r >= ry0 && o.y - o.r <= ry1;
      })))
    return true;
  // Sampled at a quarter of a cell, in cell coordinates (cell centres on the integers). At a
  // sample on a grid line (integer division keeps one exactly there) the two centres of that
  // edge, elsewhere the four corners of the grid square the sample lies in. A square the
  // segment only clips near one corner goes unsampled, but the samples either side of that
  // corner lie in squares that share it.
  const int dx = b.x - a.x;
  const int dy = b.y - a.y;
  const int steps = std::max(1, 4 * std::max(std::abs(dx), std::abs(dy)));
  for (int i = 0; i <= steps; ++i) {
    const double ux = a.x + static_cast<double>(i * dx) / steps;
    const double uy = a.y + static_cast<double>(i * dy) / steps;
    // Quarter-cell steps: runs of samples far from any wall are skipped at once.
    if (const int sure = samples_sure(ux, uy, 0.25, free_reach_, with_obstacles); sure > 1) {
      if (sure > steps - i) break;
      i += sure - 1;
      continue;
    }
    const int x0 = static_cast<int>(std::floor(ux));
    const int y0 = static_cast<int>(std::floor(uy));
    const int x1 = ux == x0 ? x0 : x0 + 1;
    const int y1 = uy == y0 ? y0 : y0 + 1;
    if (x0 < -1 || y0 < -1 || x1 > grid_.width() || y1 > grid_.height()) return false;
    if (!with_obstacles && x1 != x0 && y1 != y0) {  // the common case: one look-up
      if (square_free_[padded({x0, y0})] == 0) return false;
      continue;
    }
    for (const CellIndex c : {CellIndex{x0, y0}, CellIndex{x1, y0}, CellIndex{x0, y1}, CellIndex{x1, y1}}) {
      const auto k = padded(c);  // the padded border is blocked
      if (free_[k] == 0 || (with_obstacles && blocked_[k] == generation_)) return false;
    }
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
  if (node_.size() != n) {
    node_.assign(n, Node{});
    for (std::size_t k = 0; k < n; ++k)
      if (free_[k] == 0) node_[k].stamp = kWallStamp;
    blocked_.assign(n, 0);
  }
  ++generation_;
  const std::uint32_t open_stamp = 2 * generation_;
  const std::uint32_t closed_stamp = 2 * generation_ + 1;
  Node* node = node_.data();
  // This plan's obstacles: cells under each disc are impassable for this search only. To
  // A* they are closed from the start (a closed cell is passed over as a blocked one is);
  // string pulling reads blocked_.
  marked_.clear();
  for (const auto& o : avoid) {
    if ((o.center_m - start_m).norm() <= o.radius_m || (o.center_m - goal_m).norm() <= o.radius_m) continue;
    const CellIndex c = grid_.cell_at(o.center_m);
    const int r = static_cast<int>(std::ceil(o.radius_m / grid_.resolution_m()));
    marked_.push_back({c.x, c.y, r});
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const CellIndex k{c.x + dx, c.y + dy};
        if (dx * dx + dy * dy > r * r || !grid_.in_bounds(k)) continue;
        blocked_[padded(k)] = generation_;
        if (node[padded(k)].stamp != kWallStamp) node[padded(k)].stamp = closed_stamp;
      }
  }
  const bool any_blocked = !avoid.empty();
  // Integer octile costs (a straight step 10, a diagonal 14: sqrt(2) within 1 %) so the open
  // list can be a bucket queue (Dial's algorithm): O(1) per push and pop where a binary heap
  // paid a cache-missing log n. The twin spends most of its time here (issue 5: >= 50x).
  constexpr std::int32_t kStraight = 10, kDiagonal = 14;
  const int gx = g->x, gy = g->y;
  const auto h = [&](int x, int y) {
    const std::int32_t ax = std::abs(x - gx);
    const std::int32_t ay = std::abs(y - gy);
    return kStraight * std::max(ax, ay) + (kDiagonal - kStraight) * std::min(ax, ay);
  };
  const auto w = static_cast<std::ptrdiff_t>(stride_);
  // The heuristic is consistent, so f never decreases along a pop sequence and a child's f
  // exceeds its parent's by at most 2 * kDiagonal: a ring of that many buckets holds every
  // open f. Within a bucket, last in first out: among equal f, the newest (deepest) cell
  // goes first, which breaks ties toward the goal. Entries carry their cell's coordinates
  // (no division by the row length per pop).
  constexpr std::size_t kRing = 2 * kDiagonal + 1;
  auto& ring = buckets_;
  if (ring.size() != kRing) ring.assign(kRing, {});
  for (auto& bk : ring) bk.size = 0;
  const auto si = static_cast<std::int32_t>(padded(*s));
  const auto gi = static_cast<std::int32_t>(padded(*g));
  node[si].cost = 0;
  node[si].parent = -1;
  node[si].stamp = open_stamp;
  std::int32_t f_now = h(s->x, s->y);
  ring[static_cast<std::size_t>(f_now) % kRing].push({si, s->x, s->y});
  std::size_t open_count = 1;
  std::size_t expanded = 0;
  bool found = false;
  while (open_count > 0) {
    auto& bucket = ring[static_cast<std::size_t>(f_now) % kRing];
    if (bucket.size == 0) {
      ++f_now;
      continue;
    }
    const Open e = bucket.items[--bucket.size];
    --open_count;
    const auto ui = static_cast<std::ptrdiff_t>(e.i);
    Node& u = node[ui];
    if (u.stamp == closed_stamp) continue;
    if (u.cost + h(e.x, e.y) != f_now) continue;  // a stale entry: the cell was re-pushed cheaper
    u.stamp = closed_stamp;
    if (e.i == gi) {
      found = true;
      break;
    }
    if ((++expanded & 4095U) == 0) {
      if (stop.cancel && stop.cancel())
        return unexpected(PlanError{PlanErrorCode::kCancelled, "planning cancelled"});
      if (stop.deadline && std::chrono::steady_clock::now() > *stop.deadline)
        return unexpected(PlanError{PlanErrorCode::kDeadline, "planning deadline passed"});
    }
    const std::int32_t cost_u = u.cost;
    // A neighbour is passed over when a wall, under this plan's obstacles (closed from the
    // start) or closed (all three stamps at least closed_stamp); otherwise pushed when first
    // reached or reached cheaper.
    // (Inlined by force: called out of line, eight times per pop, it cost a fifth of the run.)
    const auto relax = [&](std::ptrdiff_t ni, std::int32_t length, int x, int y) __attribute__((always_inline)) {
      Node& v = node[ni];
      if (v.stamp >= closed_stamp) return;
      const std::int32_t nc = cost_u + length;
      if (v.stamp != open_stamp || nc < v.cost) {
        v.stamp = open_stamp;
        v.cost = nc;
        v.parent = e.i;
        ring[static_cast<std::size_t>(nc + h(x, y)) % kRing].push({static_cast<std::int32_t>(ni), x, y});
        ++open_count;
      }
    };
    // The four straight steps, then the diagonals, each only where both cells beside it are
    // free (no corner cutting), in the order the search always took them (ties are broken
    // by push order).
    const bool east = node[ui + 1].stamp != kWallStamp, west = node[ui - 1].stamp != kWallStamp;
    const bool north = node[ui + w].stamp != kWallStamp, south = node[ui - w].stamp != kWallStamp;
    relax(ui + 1, kStraight, e.x + 1, e.y);
    relax(ui - 1, kStraight, e.x - 1, e.y);
    relax(ui + w, kStraight, e.x, e.y + 1);
    relax(ui - w, kStraight, e.x, e.y - 1);
    if (east && north) relax(ui + w + 1, kDiagonal, e.x + 1, e.y + 1);
    if (west && north) relax(ui + w - 1, kDiagonal, e.x - 1, e.y + 1);
    if (east && south) relax(ui - w + 1, kDiagonal, e.x + 1, e.y - 1);
    if (west && south) relax(ui - w - 1, kDiagonal, e.x - 1, e.y - 1);
  }
  if (!found) return unexpected(PlanError{PlanErrorCode::kNoPath, "goal not reachable"});
  std::vector<CellIndex> cells;
  for (std::int32_t i = gi; i != -1; i = node[i].parent)
    cells.push_back(unpadded(static_cast<std::size_t>(i)));
  std::reverse(cells.begin(), cells.end());
  PlannedPath out;
  out.length_m = node[gi].cost / static_cast<double>(kStraight) * grid_.resolution_m();
  for (const auto& c : cells) out.cells_m.push_back(grid_.cell_center(c));
  // String pulling: from each anchor, jump to the farthest cell the segment to which keeps the
  // body clear (the cell path's own steps always do: no corner cutting).
  std::size_t anchor = 0;
  while (anchor + 1 < cells.size()) {
    // Forward greedy: extend while the segment from the anchor to the next cell is clear.
    std::size_t next = anchor + 1;
    while (next + 1 < cells.size() && body_clear(cells[anchor], cells[next + 1], any_blocked)) ++next;
    out.waypoints_m.push_back(grid_.cell_center(cells[next]));
    anchor = next;
  }
  if (out.waypoints_m.empty()) out.waypoints_m.push_back(grid_.cell_center(cells.back()));
  out.waypoints_m = round_corners(out.cells_m.front(), out.waypoints_m, any_blocked);
  return out;
}

}  // namespace centibots::robot
