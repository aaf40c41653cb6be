// Steps 1 and 2 of the paper's TG construction: vertex identification (skeleton cells with
// one neighbour or more than two; adjacent ones merged into one junction) and edge building
// by following the skeleton from vertex to vertex, recording the length.
#include <algorithm>
#include <cmath>

#include "raw_graph.hpp"

namespace centibots::spare::detail {

int RawGraph::alive_vertices() const {
  return static_cast<int>(std::count_if(vertices.begin(), vertices.end(), [](const RawVertex& v) { return v.alive; }));
}

int RawGraph::add_edge(RawEdge e) {
  const int id = static_cast<int>(edges.size());
  vertices[static_cast<std::size_t>(e.a)].edges.push_back(id);
  if (e.b != e.a) vertices[static_cast<std::size_t>(e.b)].edges.push_back(id);
  edges.push_back(std::move(e));
  return id;
}

void RawGraph::remove_edge(int e) {
  RawEdge& r = edges[static_cast<std::size_t>(e)];
  if (!r.alive) return;
  r.alive = false;
  for (const int v : {r.a, r.b}) {
    auto& inc = vertices[static_cast<std::size_t>(v)].edges;
    inc.erase(std::remove(inc.begin(), inc.end(), e), inc.end());
  }
}

namespace {

constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

class Tracer {
 public:
  Tracer(const Skeleton& s, const OccupancyGrid& grid) : s_(s), grid_(grid), tag_(s.on.size(), -1), state_(s.on) {}

  RawGraph run() {
    identify_vertices();
    for (std::size_t v = 0; v < clusters_.size(); ++v) {
      for (const std::uint32_t c : clusters_[v]) {
        for (int k = 0; k < 8; ++k) {
          const std::int64_t q = neighbour(c, k);
          if (q >= 0 && tag_[static_cast<std::size_t>(q)] < 0 && state_[static_cast<std::size_t>(q)] == 1) {
            follow(static_cast<int>(v), c, static_cast<std::uint32_t>(q));
          }
        }
      }
    }
    // Cycles without any junction: pick a cell as a vertex and follow the loop once.
    for (const std::uint32_t c : s_.cells) {
      if (state_[c] != 1 || tag_[c] >= 0) continue;
      const int v = new_vertex({c}, VertexKind::kLoop);
      for (int k = 0; k < 8; ++k) {
        const std::int64_t q = neighbour(c, k);
        if (q >= 0 && state_[static_cast<std::size_t>(q)] == 1 && tag_[static_cast<std::size_t>(q)] < 0) {
          follow(v, c, static_cast<std::uint32_t>(q));
          break;
        }
      }
    }
    return std::move(g_);
  }

 private:
  [[nodiscard]] std::int64_t neighbour(std::uint32_t i, int k) const {
    const int x = static_cast<int>(i % static_cast<std::uint32_t>(s_.width)) + kDx[k];
    const int y = static_cast<int>(i / static_cast<std::uint32_t>(s_.width)) + kDy[k];
    if (x < 0 || y < 0 || x >= s_.width || y >= s_.height) return -1;
    const std::int64_t j = static_cast<std::int64_t>(y) * s_.width + x;
    return s_.on[static_cast<std::size_t>(j)] != 0 ? j : -1;
  }
  [[nodiscard]] int degree(std::uint32_t i) const {
    int d = 0;
    for (int k = 0; k < 8; ++k) d += neighbour(i, k) >= 0 ? 1 : 0;
    return d;
  }
  [[nodiscard]] CellIndex cell(std::uint32_t i) const {
    return {static_cast<int>(i % static_cast<std::uint32_t>(s_.width)),
            static_cast<int>(i / static_cast<std::uint32_t>(s_.width))};
  }

  int new_vertex(const std::vector<std::uint32_t>& cells, VertexKind kind) {
    // The cluster's representative is its cell of largest clearance.
    std::uint32_t best = cells.front();
    for (const std::uint32_t c : cells) {
      if (s_.clearance_m[c] > s_.clearance_m[best]) best = c;
    }
    RawVertex rv;
    rv.v.cell = cell(best);
    rv.v.position_m = grid_.cell_center(rv.v.cell);
    rv.v.clearance_m = s_.clearance_m[best];
    rv.v.kind = kind;
    const int id = static_cast<int>(g_.vertices.size());
    g_.vertices.push_back(rv);
    clusters_.push_back(cells);
    for (const std::uint32_t c : cells) tag_[c] = id;
    return id;
  }

  void identify_vertices() {
    std::vector<std::uint32_t> stack;
    for (const std::uint32_t c : s_.cells) {
      const int d = degree(c);
      if (tag_[c] >= 0 || d == 2) continue;
      if (d == 0) continue;  // an isolated cell: no edge to follow
      if (d == 1) {
        new_vertex({c}, VertexKind::kEnd);
        continue;
      }
      // Adjacent cells with three or more neighbours are one junction.
      std::vector<std::uint32_t> cluster{c};
      tag_[c] = -2;
      stack.assign(1, c);
      while (!stack.empty()) {
        const std::uint32_t i = stack.back();
        stack.pop_back();
        for (int k = 0; k < 8; ++k) {
          const std::int64_t q = neighbour(i, k);
          if (q < 0) continue;
          const auto j = static_cast<std::uint32_t>(q);
          if (tag_[j] == -1 && degree(j) >= 3) {
            tag_[j] = -2;
            cluster.push_back(j);
            stack.push_back(j);
          }
        }
      }
      new_vertex(cluster, VertexKind::kJunction);
    }
  }

  void follow(int from, std::uint32_t start_cell, std::uint32_t first) {
    RawEdge e;
    e.a = from;
    std::uint32_t prev = start_cell;
    std::uint32_t cur = first;
    Eigen::Vector2d last = g_.vertices[static_cast<std::size_t>(from)].v.position_m;
    double len = 0.0;
    const auto step = [&](std::uint32_t c) {
      const Eigen::Vector2d p = grid_.cell_center(cell(c));
      len += (p - last).norm();
      last = p;
    };
    while (true) {
      if (tag_[cur] >= 0) {  // reached a vertex
        e.b = tag_[cur];
        // Back to its own vertex without a single skeleton cell: the walk never left the
        // junction blob, so there is no edge to record.
        if (e.b == from && e.cells.empty()) return;
        break;
      }
      state_[cur] = 2;
      e.cells.push_back(cell(cur));
      step(cur);
      std::int64_t next = -1;
      for (int k = 0; k < 8 && next < 0; ++k) {
        const std::int64_t q = neighbour(cur, k);
        if (q < 0 || static_cast<std::uint32_t>(q) == prev) continue;
        const auto j = static_cast<std::size_t>(q);
        if (tag_[j] >= 0 && !(tag_[j] == from && e.cells.size() < 2)) next = q;
        else if (tag_[j] < 0 && state_[j] == 1) next = q;
      }
      if (next < 0) {
        // Back at a vertex cell adjacent to the previous one (or a broken line): close here.
        for (int k = 0; k < 8 && next < 0; ++k) {
          const std::int64_t q = neighbour(cur, k);
          if (q >= 0 && tag_[static_cast<std::size_t>(q)] >= 0) next = q;
        }
        if (next < 0) return;
      }
      prev = cur;
      cur = static_cast<std::uint32_t>(next);
    }
    const Eigen::Vector2d end = g_.vertices[static_cast<std::size_t>(e.b)].v.position_m;
    len += (end - last).norm();
    e.length_m = len;
    g_.add_edge(std::move(e));
  }

  const Skeleton& s_;
  const OccupancyGrid& grid_;
  std::vector<std::int32_t> tag_;    // vertex id of vertex cells, -1 otherwise
  std::vector<std::uint8_t> state_;  // 1 skeleton, 2 already on an edge
  std::vector<std::vector<std::uint32_t>> clusters_;
  RawGraph g_;
};

}  // namespace

RawGraph trace_skeleton(const Skeleton& s, const OccupancyGrid& grid) { return Tracer(s, grid).run(); }

}  // namespace centibots::spare::detail
