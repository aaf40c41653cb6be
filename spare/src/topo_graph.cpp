#include "centibots/spare/topo_graph.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/biconnected_components.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <limits>

namespace centibots::spare {

int TopoGraph::add_vertex(const TgVertex& v) {
  vertices_.push_back(v);
  incident_.emplace_back();
  return static_cast<int>(vertices_.size()) - 1;
}

int TopoGraph::add_edge(TgEdge e) {
  const int id = static_cast<int>(edges_.size());
  incident_[static_cast<std::size_t>(e.a)].push_back(id);
  if (e.b != e.a) incident_[static_cast<std::size_t>(e.b)].push_back(id);
  edges_.push_back(std::move(e));
  return id;
}

int TopoGraph::max_degree() const {
  int m = 0;
  for (int v = 0; v < vertex_count(); ++v) m = std::max(m, degree(v));
  return m;
}

std::optional<int> TopoGraph::nearest_vertex(const Eigen::Vector2d& p_m) const {
  std::optional<int> best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int v = 0; v < vertex_count(); ++v) {
    const double d2 = (vertex(v).position_m - p_m).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = v;
    }
  }
  return best;
}

namespace {
using BGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                     boost::property<boost::edge_weight_t, double>>;
}  // namespace

GraphFacts::GraphFacts(const TopoGraph& g) : n_(g.vertex_count()) {
  const auto n = static_cast<std::size_t>(n_);
  dist_.assign(n * n, std::numeric_limits<float>::infinity());
  pred_.assign(n * n, -1);
  articulation_.assign(n, 0);
  max_degree_ = g.max_degree();
  if (n_ == 0) return;
  BGraph bg(n);
  for (const TgEdge& e : g.edges()) {
    if (e.a != e.b) boost::add_edge(static_cast<std::size_t>(e.a), static_cast<std::size_t>(e.b), e.length_m, bg);
  }
  // Repeated Dijkstra: lengths are non-negative, so Johnson's reweighting is the identity.
  std::vector<double> d(n);
  std::vector<std::size_t> p(n);
  for (std::size_t s = 0; s < n; ++s) {
    boost::dijkstra_shortest_paths(bg, s, boost::predecessor_map(p.data()).distance_map(d.data()));
    for (std::size_t t = 0; t < n; ++t) {
      if (d[t] < std::numeric_limits<double>::max()) {
        dist_[s * n + t] = static_cast<float>(d[t]);
        pred_[s * n + t] = t == s ? -1 : static_cast<std::int32_t>(p[t]);
      } else {
        connected_ = false;
      }
    }
  }
  std::vector<std::size_t> aps;
  boost::articulation_points(bg, std::back_inserter(aps));
  for (const std::size_t v : aps) articulation_[v] = 1;
}

std::vector<int> GraphFacts::path(int a, int b) const {
  std::vector<int> out;
  if (!std::isfinite(distance_m(a, b))) return out;
  const auto n = static_cast<std::size_t>(n_);
  for (int v = b; v != -1 && v != a; v = pred_[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(v)]) {
    out.push_back(v);
  }
  out.push_back(a);
  std::reverse(out.begin(), out.end());
  return out;
}

int GraphFacts::articulation_count() const {
  return static_cast<int>(std::count(articulation_.begin(), articulation_.end(), 1));
}

std::vector<int> backbone(const GraphFacts& facts, int ooi_vertex, int command_center_vertex) {
  return facts.path(ooi_vertex, command_center_vertex);
}

}  // namespace centibots::spare
