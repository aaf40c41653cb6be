// Step 3 of the paper's TG construction: graph filtering and simplification.
#include <algorithm>

#include "raw_graph.hpp"

namespace centibots::spare::detail {
namespace {

// Merges vertex `gone` into `keep` along edge `e` (whose cells are dropped: it is short).
void contract(RawGraph& g, int e, int keep, int gone) {
  g.remove_edge(e);
  RawVertex& rv = g.vertices[static_cast<std::size_t>(gone)];
  const std::vector<int> moved = rv.edges;
  for (const int m : moved) {
    RawEdge& r = g.edges[static_cast<std::size_t>(m)];
    if (r.a == gone) r.a = keep;
    if (r.b == gone) r.b = keep;
    auto& inc = g.vertices[static_cast<std::size_t>(keep)].edges;
    if (std::find(inc.begin(), inc.end(), m) == inc.end()) inc.push_back(m);
  }
  rv.edges.clear();
  rv.alive = false;
}

// Joins the two edges through a pass-through vertex v (degree 2) into one.
void dissolve(RawGraph& g, int v) {
  const auto inc = g.vertices[static_cast<std::size_t>(v)].edges;
  if (inc.size() != 2 || inc[0] == inc[1]) return;
  RawEdge e1 = g.edges[static_cast<std::size_t>(inc[0])];
  RawEdge e2 = g.edges[static_cast<std::size_t>(inc[1])];
  if (e1.a == e1.b || e2.a == e2.b) return;
  // Orient e1 as x -> v and e2 as v -> y.
  if (e1.a == v) {
    std::swap(e1.a, e1.b);
    std::reverse(e1.cells.begin(), e1.cells.end());
  }
  if (e2.b == v) {
    std::swap(e2.a, e2.b);
    std::reverse(e2.cells.begin(), e2.cells.end());
  }
  RawEdge joined;
  joined.a = e1.a;
  joined.b = e2.b;
  joined.length_m = e1.length_m + e2.length_m;
  joined.cells = std::move(e1.cells);
  joined.cells.push_back(g.vertices[static_cast<std::size_t>(v)].v.cell);
  joined.cells.insert(joined.cells.end(), e2.cells.begin(), e2.cells.end());
  g.remove_edge(inc[0]);
  g.remove_edge(inc[1]);
  g.vertices[static_cast<std::size_t>(v)].alive = false;
  g.add_edge(std::move(joined));
}

// Junctions left with two edges are plain skeleton again.
void dissolve_all(RawGraph& g) {
  for (std::size_t v = 0; v < g.vertices.size(); ++v) {
    const RawVertex& rv = g.vertices[v];
    if (rv.alive && rv.v.kind == VertexKind::kJunction && rv.edges.size() == 2) dissolve(g, static_cast<int>(v));
  }
}

int rank(const RawVertex& v) { return v.v.kind == VertexKind::kJunction ? 1 : 0; }

}  // namespace

void simplify(RawGraph& g, const TgOptions& o) {
  // Redundant vertices: the ends of very short edges are one place.
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const RawEdge& r = g.edges[e];
      if (!r.alive || r.a == r.b || r.length_m >= o.merge_length_m) continue;
      const RawVertex& va = g.vertices[static_cast<std::size_t>(r.a)];
      const RawVertex& vb = g.vertices[static_cast<std::size_t>(r.b)];
      const bool keep_a = rank(va) != rank(vb) ? rank(va) > rank(vb) : va.v.clearance_m >= vb.v.clearance_m;
      const int a = r.a;
      const int b = r.b;
      contract(g, static_cast<int>(e), keep_a ? a : b, keep_a ? b : a);
      changed = true;
    }
  }
  // Short dead ends off a junction are wall-noise spurs.
  for (int pass = 0; pass < 3; ++pass) {
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const RawEdge& r = g.edges[e];
      if (!r.alive || r.a == r.b) continue;
      const int da = g.degree(r.a);
      const int db = g.degree(r.b);
      if ((da == 1 && db >= 3) || (db == 1 && da >= 3)) {
        const int end = da == 1 ? r.a : r.b;
        const double junction_c = g.vertices[static_cast<std::size_t>(da == 1 ? r.b : r.a)].v.clearance_m;
        if (r.length_m >= std::max(o.spur_min_length_m, o.spur_clearance_ratio * junction_c)) continue;
        g.remove_edge(static_cast<int>(e));
        g.vertices[static_cast<std::size_t>(end)].alive = false;
      }
    }
    dissolve_all(g);
  }
  // Tiny loops carry no place worth a goal.
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const RawEdge& r = g.edges[e];
    if (r.alive && r.a == r.b && r.length_m < 3.0 * std::max(o.merge_length_m, 0.3)) g.remove_edge(static_cast<int>(e));
  }
  dissolve_all(g);
  // Vertices that lost every edge, except a graph reduced to one vertex.
  if (g.alive_vertices() > 1) {
    for (RawVertex& rv : g.vertices) {
      if (rv.alive && rv.edges.empty()) rv.alive = false;
    }
  }
  for (RawVertex& rv : g.vertices) {
    if (!rv.alive || rv.v.kind == VertexKind::kLoop) continue;
    rv.v.kind = rv.edges.size() == 1 ? VertexKind::kEnd : (rv.edges.size() >= 3 ? VertexKind::kJunction : rv.v.kind);
  }
}

}  // namespace centibots::spare::detail
