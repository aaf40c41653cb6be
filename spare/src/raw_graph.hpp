#pragma once
// Private: the mutable graph the builder traces and the filters edit before it becomes a TG.
#include <vector>

#include "centibots/spare/skeleton.hpp"
#include "centibots/spare/tg_builder.hpp"
#include "centibots/spare/topo_graph.hpp"

namespace centibots::spare::detail {

struct RawVertex {
  TgVertex v;
  bool alive = true;
  std::vector<int> edges;  // incident edge ids (a self-loop appears once)
};

struct RawEdge {
  int a = 0;
  int b = 0;
  double length_m = 0.0;
  std::vector<CellIndex> cells;  // from a to b
  AreaType type = AreaType::kRoom;
  bool alive = true;
};

struct RawGraph {
  std::vector<RawVertex> vertices;
  std::vector<RawEdge> edges;
  [[nodiscard]] int alive_vertices() const;
  [[nodiscard]] int degree(int v) const { return static_cast<int>(vertices[static_cast<std::size_t>(v)].edges.size()); }
  int add_edge(RawEdge e);
  void remove_edge(int e);
  [[nodiscard]] int other(int e, int v) const {
    const RawEdge& r = edges[static_cast<std::size_t>(e)];
    return r.a == v ? r.b : r.a;
  }
};

/// Steps 1-2: vertex identification and edge following on the skeleton.
RawGraph trace_skeleton(const Skeleton& s, const OccupancyGrid& grid);
/// Step 3: merge redundant vertices, drop short spurs and tiny loops, dissolve pass-throughs.
void simplify(RawGraph& g, const TgOptions& o);
/// Room or corridor per edge from clearance and the neighbouring edges.
void classify(RawGraph& g, const Skeleton& s, const OccupancyGrid& grid, const TgOptions& o);
/// Section 3.2: vertices along each edge at the sensor-range spacing; returns the final TG.
TopoGraph finalize(const RawGraph& g, const Skeleton& s, const OccupancyGrid& grid, const TgOptions& o);

/// Completeness: vertices off the skeleton where no vertex sees the floor; returns how many
/// were added and sets the unseen fraction of the robot-reachable free cells.
int complete_coverage(TopoGraph& tg, const Skeleton& s, const OccupancyGrid& grid, const TgOptions& o,
                      double& unseen_fraction);

}  // namespace centibots::spare::detail
