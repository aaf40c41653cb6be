// Topological typing (room or corridor, paper section 3.1) and the vertices added along
// each edge (section 3.2, figure 7), then the final TG.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "raw_graph.hpp"

namespace centibots::spare::detail {
namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) {
    while (p[static_cast<std::size_t>(x)] != x) x = p[static_cast<std::size_t>(x)] = p[static_cast<std::size_t>(p[static_cast<std::size_t>(x)])];
    return x;
  }
  void join(int a, int b) { p[static_cast<std::size_t>(find(a))] = find(b); }
};

float clearance_at(const Skeleton& s, CellIndex c) {
  return s.clearance_m[static_cast<std::size_t>(c.y) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(c.x)];
}

// How an edge leaves vertex v: the direction and mean clearance over its first metres.
struct Leg {
  int edge;
  Eigen::Vector2d dir;
  double clearance;
};

Leg leg_of(const RawGraph& g, int e, int v, const Skeleton& s, const OccupancyGrid& grid) {
  const RawEdge& r = g.edges[static_cast<std::size_t>(e)];
  const auto n = r.cells.size();
  const std::size_t k = std::min<std::size_t>(n, static_cast<std::size_t>(std::ceil(1.5 / grid.resolution_m())));
  const Eigen::Vector2d p0 = g.vertices[static_cast<std::size_t>(v)].v.position_m;
  double c = 0.0;
  Eigen::Vector2d far = g.vertices[static_cast<std::size_t>(g.other(e, v))].v.position_m;
  for (std::size_t i = 0; i < k; ++i) {
    const CellIndex cell = r.a == v ? r.cells[i] : r.cells[n - 1 - i];
    c += clearance_at(s, cell);
    far = grid.cell_center(cell);
  }
  const Eigen::Vector2d d = far - p0;
  return {e, d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero(),
          k > 0 ? c / static_cast<double>(k) : g.vertices[static_cast<std::size_t>(v)].v.clearance_m};
}

}  // namespace

void classify(RawGraph& g, const Skeleton& s, const OccupancyGrid& grid, const TgOptions& o) {
  // Chains: at each vertex, pair the incident edges that continue each other (nearly
  // straight, similar clearance), greedily by straightness. A corridor is a long chain of
  // corridor-like width; a corridor broken by every door junction is still one chain.
  UnionFind uf(g.edges.size());
  for (std::size_t v = 0; v < g.vertices.size(); ++v) {
    const RawVertex& rv = g.vertices[v];
    if (!rv.alive || rv.edges.size() < 2) continue;
    std::vector<Leg> legs;
    for (const int e : rv.edges) {
      if (g.edges[static_cast<std::size_t>(e)].a != g.edges[static_cast<std::size_t>(e)].b) {
        legs.push_back(leg_of(g, e, static_cast<int>(v), s, grid));
      }
    }
    struct Pair {
      double score;
      std::size_t i, j;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < legs.size(); ++i) {
      for (std::size_t j = i + 1; j < legs.size(); ++j) {
        const double cosang = legs[i].dir.dot(legs[j].dir);
        const double ratio = std::min(legs[i].clearance, legs[j].clearance) /
                             std::max(1e-9, std::max(legs[i].clearance, legs[j].clearance));
        if (cosang < -0.7 && ratio > 0.7) pairs.push_back({cosang, i, j});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.score < b.score; });
    std::vector<bool> used(legs.size(), false);
    for (const Pair& p : pairs) {
      if (used[p.i] || used[p.j]) continue;
      used[p.i] = used[p.j] = true;
      uf.join(legs[p.i].edge, legs[p.j].edge);
    }
  }
  std::vector<double> chain_len(g.edges.size(), 0.0);
  std::vector<double> chain_clear(g.edges.size(), 0.0);
  std::vector<double> edge_clear(g.edges.size(), 0.0);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const RawEdge& r = g.edges[e];
    if (!r.alive) continue;
    double c = 0.0;
    for (const CellIndex& cell : r.cells) c += clearance_at(s, cell);
    edge_clear[e] = r.cells.empty() ? g.vertices[static_cast<std::size_t>(r.a)].v.clearance_m
                                    : c / static_cast<double>(r.cells.size());
    const auto root = static_cast<std::size_t>(uf.find(static_cast<int>(e)));
    chain_len[root] += r.length_m;
    chain_clear[root] += r.length_m * edge_clear[e];
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    RawEdge& r = g.edges[e];
    if (!r.alive) continue;
    const auto root = static_cast<std::size_t>(uf.find(static_cast<int>(e)));
    const double len = chain_len[root];
    const double mean_c = len > 0 ? chain_clear[root] / len : edge_clear[e];
    const bool corridor = len >= o.corridor_min_length_m && mean_c >= o.corridor_half_width_min_m &&
                          mean_c <= o.corridor_half_width_max_m &&
                          edge_clear[e] <= 1.3 * o.corridor_half_width_max_m;
    r.type = corridor ? AreaType::kCorridor : AreaType::kRoom;
  }
  for (RawVertex& rv : g.vertices) {
    if (!rv.alive) continue;
    rv.v.type = AreaType::kRoom;
    for (const int e : rv.edges) {
      if (g.edges[static_cast<std::size_t>(e)].type == AreaType::kCorridor) rv.v.type = AreaType::kCorridor;
    }
  }
}

TopoGraph finalize(const RawGraph& g, const Skeleton& s, const OccupancyGrid& grid, const TgOptions& o) {
  TopoGraph tg;
  std::vector<int> id(g.vertices.size(), -1);
  for (std::size_t v = 0; v < g.vertices.size(); ++v) {
    if (g.vertices[v].alive) id[v] = tg.add_vertex(g.vertices[v].v);
  }
  const double spacing = o.extra_vertex_spacing_ratio * o.sensor_range_m;
  for (const RawEdge& r : g.edges) {
    if (!r.alive) continue;
    const int a = id[static_cast<std::size_t>(r.a)];
    const int b = id[static_cast<std::size_t>(r.b)];
    if (a < 0 || b < 0) continue;
    // Arc length at each cell, from a's position to b's.
    std::vector<double> arc(r.cells.size());
    Eigen::Vector2d last = tg.vertex(a).position_m;
    double acc = 0.0;
    for (std::size_t i = 0; i < r.cells.size(); ++i) {
      const Eigen::Vector2d p = grid.cell_center(r.cells[i]);
      acc += (p - last).norm();
      arc[i] = acc;
      last = p;
    }
    const double total = acc + (tg.vertex(b).position_m - last).norm();
    int pieces = std::max(1, static_cast<int>(std::ceil(total / spacing - 1e-9)));
    if (a == b) pieces = std::max(pieces, 3);  // a loop becomes a cycle of real vertices
    if (static_cast<int>(r.cells.size()) < pieces) pieces = std::max(1, static_cast<int>(r.cells.size()));
    if (a == b && pieces < 3) continue;
    std::size_t begin = 0;
    int from = a;
    double from_arc = 0.0;
    for (int k = 1; k <= pieces; ++k) {
      int to = b;
      std::size_t end = r.cells.size();
      double to_arc = total;
      const bool split = k < pieces && begin < r.cells.size();
      if (split) {
        const double target = total * k / pieces;
        std::size_t i = static_cast<std::size_t>(std::lower_bound(arc.begin(), arc.end(), target) - arc.begin());
        i = std::clamp<std::size_t>(i, begin, r.cells.size() - 1);
        TgVertex nv;
        nv.cell = r.cells[i];
        nv.position_m = grid.cell_center(nv.cell);
        nv.clearance_m = clearance_at(s, nv.cell);
        nv.kind = VertexKind::kAdded;
        nv.type = r.type;
        to = tg.add_vertex(nv);
        end = i;
        to_arc = arc[i];
      }
      TgEdge e;
      e.a = from;
      e.b = to;
      e.type = r.type;
      e.length_m = std::max(0.0, to_arc - from_arc);
      e.cells.assign(r.cells.begin() + static_cast<std::ptrdiff_t>(begin), r.cells.begin() + static_cast<std::ptrdiff_t>(end));
      double mn = std::min(tg.vertex(from).clearance_m, tg.vertex(to).clearance_m);
      double sum = 0.0;
      for (const CellIndex& c : e.cells) {
        mn = std::min<double>(mn, clearance_at(s, c));
        sum += clearance_at(s, c);
      }
      e.min_clearance_m = mn;
      e.mean_clearance_m = e.cells.empty() ? mn : sum / static_cast<double>(e.cells.size());
      if (from != to) tg.add_edge(std::move(e));
      if (!split) break;
      from = to;
      from_arc = to_arc;
      begin = end + 1;
    }
  }
  return tg;
}

}  // namespace centibots::spare::detail
