#pragma once
// The topological graph TG (paper, section 3.1): vertices are goals a robot can occupy,
// edges are skeleton components a robot can follow. Plus the facts computed once after
// construction: all-pairs shortest paths (repeated Dijkstra, Boost.Graph; the paper used
// Johnson's algorithm, which is the same on non-negative lengths), articulation points and
// the maximum degree. This is the API dispatchers and robots use.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::spare {

enum class AreaType : std::uint8_t { kRoom, kCorridor };
enum class VertexKind : std::uint8_t {
  kEnd,       ///< skeleton cell with one neighbour
  kJunction,  ///< skeleton cells with more than two neighbours (merged into one vertex)
  kLoop,      ///< a cell picked on a skeleton cycle that has no junction
  kAdded,     ///< added along a long edge at the sensor-range spacing (paper, figure 7)
  kCoverage,  ///< added off the skeleton where no vertex sees the floor (completeness)
};

struct TgVertex {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  CellIndex cell;
  VertexKind kind = VertexKind::kEnd;
  AreaType type = AreaType::kRoom;
  double clearance_m = 0.0;  ///< distance to the nearest obstacle
};

struct TgEdge {
  int a = 0;
  int b = 0;
  double length_m = 0.0;  ///< along the skeleton
  AreaType type = AreaType::kRoom;
  double min_clearance_m = 0.0;
  double mean_clearance_m = 0.0;
  std::vector<CellIndex> cells;  ///< skeleton cells from a to b (the Voronoi component)
};

class TopoGraph {
 public:
  int add_vertex(const TgVertex& v);
  int add_edge(TgEdge e);
  [[nodiscard]] int vertex_count() const { return static_cast<int>(vertices_.size()); }
  [[nodiscard]] int edge_count() const { return static_cast<int>(edges_.size()); }
  [[nodiscard]] const TgVertex& vertex(int v) const { return vertices_[static_cast<std::size_t>(v)]; }
  TgVertex& vertex(int v) { return vertices_[static_cast<std::size_t>(v)]; }
  [[nodiscard]] const TgEdge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  std::vector<CellIndex>& edge_cells(int e) { return edges_[static_cast<std::size_t>(e)].cells; }
  [[nodiscard]] const std::vector<TgVertex>& vertices() const { return vertices_; }
  [[nodiscard]] const std::vector<TgEdge>& edges() const { return edges_; }
  /// ids of the edges incident to v
  [[nodiscard]] const std::vector<int>& incident(int v) const { return incident_[static_cast<std::size_t>(v)]; }
  [[nodiscard]] int degree(int v) const { return static_cast<int>(incident(v).size()); }
  [[nodiscard]] int max_degree() const;
  /// the vertex closest to a world point (straight line), nullopt when the graph is empty
  [[nodiscard]] std::optional<int> nearest_vertex(const Eigen::Vector2d& p_m) const;

 private:
  std::vector<TgVertex> vertices_;
  std::vector<TgEdge> edges_;
  std::vector<std::vector<int>> incident_;
};

/// Facts computed once after construction.
class GraphFacts {
 public:
  GraphFacts() = default;
  explicit GraphFacts(const TopoGraph& g);

  [[nodiscard]] int size() const { return n_; }
  /// shortest path length along TG edges, metres; +inf when unreachable
  [[nodiscard]] double distance_m(int a, int b) const {
    return dist_[static_cast<std::size_t>(a) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(b)];
  }
  /// vertices from a to b inclusive; empty when unreachable
  [[nodiscard]] std::vector<int> path(int a, int b) const;
  [[nodiscard]] bool is_articulation(int v) const { return articulation_[static_cast<std::size_t>(v)] != 0; }
  [[nodiscard]] int articulation_count() const;
  [[nodiscard]] int max_degree() const { return max_degree_; }
  /// true when every vertex reaches every other
  [[nodiscard]] bool connected() const { return connected_; }

 private:
  int n_ = 0;
  std::vector<float> dist_;
  std::vector<std::int32_t> pred_;  // pred_[s * n + t]: the vertex before t on the path from s
  std::vector<std::uint8_t> articulation_;
  int max_degree_ = 0;
  bool connected_ = true;
};

/// The backbone: the shortest path OOI -> command centre, as vertex ids (paper, c6: "BB").
std::vector<int> backbone(const GraphFacts& facts, int ooi_vertex, int command_center_vertex);

}  // namespace centibots::spare
