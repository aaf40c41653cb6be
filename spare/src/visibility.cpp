#include "centibots/spare/visibility.hpp"

#include <cmath>
#include <cstdlib>
#include <deque>

namespace centibots::spare {
namespace {

// Marks (once per stamp) the free cells on the Bresenham ray from c towards c + (dx, dy).
void cast(const OccupancyGrid& g, CellIndex c, int dx, int dy, double range2, std::vector<int>& stamp, int id,
          std::vector<std::size_t>& out) {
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
    const std::size_t i = g.index(p);
    if (stamp[i] != id) {
      stamp[i] = id;
      out.push_back(i);
    }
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

VertexVisibility vertex_visibility(const OccupancyGrid& g, const TopoGraph& tg, double range_m,
                                   double min_seen_fraction) {
  const int n = tg.vertex_count();
  VertexVisibility out;
  out.sees.assign(static_cast<std::size_t>(n), {});
  out.region_cells.assign(static_cast<std::size_t>(n), 0);
  // Geodesic Voronoi regions: one multi-source BFS over free cells from all vertices.
  std::vector<std::int32_t> label(g.cell_count(), -1);
  std::deque<std::size_t> q;
  std::vector<CellIndex> cells(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const CellIndex c = g.cell_at(tg.vertex(v).position_m);
    cells[static_cast<std::size_t>(v)] = c;
    if (g.is_free(c) && label[g.index(c)] < 0) {
      label[g.index(c)] = v;
      q.push_back(g.index(c));
    }
  }
  while (!q.empty()) {
    const std::size_t i = q.front();
    q.pop_front();
    ++out.region_cells[static_cast<std::size_t>(label[i])];
    const CellIndex c = g.cell_of_index(i);
    for (const CellIndex nb : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                               CellIndex{c.x, c.y - 1}}) {
      if (g.is_free(nb) && label[g.index(nb)] < 0) {
        label[g.index(nb)] = label[i];
        q.push_back(g.index(nb));
      }
    }
  }
  const int r = static_cast<int>(std::ceil(range_m / g.resolution_m()));
  const double range2 = (range_m / g.resolution_m()) * (range_m / g.resolution_m());
  std::vector<int> stamp(g.cell_count(), -1);
  std::vector<std::size_t> seen;
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  std::vector<int> touched;
  for (int v = 0; v < n; ++v) {
    const CellIndex c = cells[static_cast<std::size_t>(v)];
    if (!g.is_free(c)) continue;
    seen.clear();
    for (int i = -r; i <= r; ++i) {
      cast(g, c, i, r, range2, stamp, v, seen);
      cast(g, c, i, -r, range2, stamp, v, seen);
      cast(g, c, r, i, range2, stamp, v, seen);
      cast(g, c, -r, i, range2, stamp, v, seen);
    }
    touched.clear();
    for (const std::size_t i : seen) {
      const int u = label[i];
      if (u < 0) continue;
      if (count[static_cast<std::size_t>(u)]++ == 0) touched.push_back(u);
    }
    for (const int u : touched) {
      const int total = out.region_cells[static_cast<std::size_t>(u)];
      if (u != v && total > 0 && count[static_cast<std::size_t>(u)] >= min_seen_fraction * total) {
        out.sees[static_cast<std::size_t>(v)].push_back(u);
      }
      count[static_cast<std::size_t>(u)] = 0;
    }
  }
  return out;
}

}  // namespace centibots::spare
