// Completeness (paper, 3.1, constraint 3: "the entire area must be covered by some n"): the
// skeleton keeps to the middle of free space, so the corners of a hall wider than twice the
// sensor range are seen from no vertex. We add vertices there, each linked by a straight
// edge (clear of obstacles by the robot radius) to a vertex in line of sight.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "raw_graph.hpp"

namespace centibots::spare::detail {
namespace {

// Cells on the Bresenham line a -> b (both included).
std::vector<CellIndex> line(CellIndex a, CellIndex b) {
  std::vector<CellIndex> out;
  const int dx = std::abs(b.x - a.x);
  const int dy = -std::abs(b.y - a.y);
  const int sx = a.x < b.x ? 1 : -1;
  const int sy = a.y < b.y ? 1 : -1;
  int err = dx + dy;
  for (CellIndex p = a;;) {
    out.push_back(p);
    if (p == b) return out;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      p.x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      p.y += sy;
    }
  }
}

class Viewer {
 public:
  Viewer(const OccupancyGrid& g, double range_m) : g_(g), seen_(g.cell_count(), 0), reach_(nullptr) {
    // The rays are the same from every cell: Bresenham lines to the square's border,
    // cut at the range.
    const int r = static_cast<int>(std::ceil(range_m / g.resolution_m()));
    const double range2 = (range_m / g.resolution_m()) * (range_m / g.resolution_m());
    for (int i = -r; i <= r; ++i) {
      for (const CellIndex end : {CellIndex{i, r}, CellIndex{i, -r}, CellIndex{r, i}, CellIndex{-r, i}}) {
        std::vector<CellIndex> ray;
        for (const CellIndex& p : line({0, 0}, end)) {
          if (static_cast<double>(p.x * p.x + p.y * p.y) > range2) break;
          ray.push_back(p);
        }
        rays_.push_back(std::move(ray));
      }
    }
  }
  void look_from(CellIndex c) {
    if (!g_.is_free(c)) return;
    for (const std::vector<CellIndex>& ray : rays_) {
      for (const CellIndex& p : ray) {
        const CellIndex q{c.x + p.x, c.y + p.y};
        if (!g_.is_free(q)) break;
        const std::size_t i = g_.index(q);
        if (seen_[i] == 0 && reach_ != nullptr && (*reach_)[i] != 0) --*unseen_;
        seen_[i] = 1;
      }
    }
  }
  [[nodiscard]] bool seen(std::size_t i) const { return seen_[i] != 0; }
  /// From now on, count the newly seen cells that are marked in `reach`.
  void count_in(const std::vector<std::uint8_t>& reach, std::size_t& unseen) {
    reach_ = &reach;
    unseen_ = &unseen;
  }

 private:
  const OccupancyGrid& g_;
  std::vector<std::uint8_t> seen_;
  std::vector<std::vector<CellIndex>> rays_;
  const std::vector<std::uint8_t>* reach_;
  std::size_t* unseen_ = nullptr;
};

// Free only where every cell is free (so what it sees, the fine grid sees too).
OccupancyGrid coarse_view_grid(const OccupancyGrid& g, int f) {
  if (f <= 1) return g;
  const int w = (g.width() + f - 1) / f;
  const int h = (g.height() + f - 1) / f;
  OccupancyGrid out(w, h, g.resolution_m() * f, g.origin_m(), OccupancyGrid::kFree);
  for (int y = 0; y < h * f; ++y) {
    for (int x = 0; x < w * f; ++x) {
      if (!g.is_free({x, y})) out.set({x / f, y / f}, OccupancyGrid::kOccupied);
    }
  }
  return out;
}

}  // namespace

int complete_coverage(TopoGraph& tg, const Skeleton& s, const OccupancyGrid& g, const TgOptions& o,
                      double& unseen_fraction) {
  // Seeing is checked on a 0.2 m grid: completeness needs no finer, and it is 4x cheaper.
  const int f = std::max(1, static_cast<int>(std::lround(0.2 / g.resolution_m())));
  const OccupancyGrid vg = coarse_view_grid(g, f);
  const auto clearance_at = [&](CellIndex coarse) {
    const CellIndex c = g.cell_at(vg.cell_center(coarse));
    return g.in_bounds(c) ? s.clearance_m[g.index(c)] : 0.0F;
  };
  Viewer view(vg, o.sensor_range_m);
  for (const TgVertex& v : tg.vertices()) view.look_from(vg.cell_at(v.position_m));
  // The floor that matters: free cells 4-connected to a vertex.
  std::vector<std::uint8_t> reach(vg.cell_count(), 0);
  std::vector<std::size_t> stack;
  for (const TgVertex& v : tg.vertices()) {
    const CellIndex c = vg.cell_at(v.position_m);
    if (vg.is_free(c) && reach[vg.index(c)] == 0) {
      reach[vg.index(c)] = 1;
      stack.push_back(vg.index(c));
    }
  }
  std::size_t total = 0;
  while (!stack.empty()) {
    const CellIndex c = vg.cell_of_index(stack.back());
    stack.pop_back();
    ++total;
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1}, CellIndex{c.x, c.y - 1}}) {
      if (vg.is_free(n) && reach[vg.index(n)] == 0) {
        reach[vg.index(n)] = 1;
        stack.push_back(vg.index(n));
      }
    }
  }
  std::size_t unseen = 0;
  for (std::size_t i = 0; i < reach.size(); ++i) unseen += (reach[i] != 0 && !view.seen(i)) ? 1 : 0;
  view.count_in(reach, unseen);
  // Candidates: unseen cells a robot fits on, the most open first (the middle of what is missed).
  const auto radius = static_cast<float>(o.robot_radius_m);
  std::vector<std::pair<float, std::uint32_t>> cand;
  for (std::size_t i = 0; i < reach.size(); ++i) {
    if (reach[i] == 0 || view.seen(i)) continue;
    const float c = clearance_at(vg.cell_of_index(i));
    if (c >= radius) cand.emplace_back(c, static_cast<std::uint32_t>(i));
  }
  std::sort(cand.begin(), cand.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  int added = 0;
  const double max_link = 2.0 * o.sensor_range_m;
  for (const auto& [cl, i] : cand) {
    if (static_cast<double>(unseen) <= o.max_unseen_fraction * static_cast<double>(total)) break;
    if (added >= o.max_coverage_vertices) break;
    if (view.seen(i)) continue;
    const CellIndex c = g.cell_at(vg.cell_center(vg.cell_of_index(i)));
    const Eigen::Vector2d p = g.cell_center(c);
    // Link to the nearest vertex whose straight segment keeps the robot clear.
    int best = -1;
    double best_d = max_link;
    std::vector<CellIndex> best_cells;
    for (int v = 0; v < tg.vertex_count(); ++v) {
      const double d = (tg.vertex(v).position_m - p).norm();
      if (d >= best_d) continue;
      std::vector<CellIndex> cells = line(c, g.cell_at(tg.vertex(v).position_m));
      const bool clear = std::all_of(cells.begin(), cells.end(), [&](CellIndex q) {
        return g.is_free(q) && s.clearance_m[g.index(q)] >= radius;
      });
      if (clear) {
        best = v;
        best_d = d;
        best_cells = std::move(cells);
      }
    }
    if (best < 0) continue;
    TgVertex nv;
    nv.cell = c;
    nv.position_m = p;
    nv.kind = VertexKind::kCoverage;
    nv.type = tg.vertex(best).type;
    nv.clearance_m = s.clearance_m[g.index(c)];
    const int id = tg.add_vertex(nv);
    TgEdge e;
    e.a = id;
    e.b = best;
    e.length_m = best_d;
    e.type = nv.type;
    e.cells.assign(best_cells.begin() + 1, best_cells.end() - 1);
    double mn = std::min(nv.clearance_m, tg.vertex(best).clearance_m);
    double sum = 0.0;
    for (const CellIndex& q : e.cells) {
      mn = std::min<double>(mn, s.clearance_m[g.index(q)]);
      sum += s.clearance_m[g.index(q)];
    }
    e.min_clearance_m = mn;
    e.mean_clearance_m = e.cells.empty() ? mn : sum / static_cast<double>(e.cells.size());
    tg.add_edge(std::move(e));
    view.look_from(vg.cell_at(p));
    ++added;
  }
  unseen_fraction = total == 0 ? 0.0 : static_cast<double>(unseen) / static_cast<double>(total);
  return added;
}

}  // namespace centibots::spare::detail
