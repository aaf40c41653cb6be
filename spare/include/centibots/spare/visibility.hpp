#pragma once
// Which TG vertices a robot standing on a vertex sees, for c5's coverage term. Each vertex
// stands for the free cells closest to it along free space (a geodesic Voronoi region, so no
// region leaks through a wall); v sees u when v's camera (range R, line of sight, 360 degrees)
// sees at least `min_seen_fraction` of u's region. Seeing u's position through a door is not
// enough: the room behind it must be seen.
#include <vector>

#include "centibots/common/occupancy_grid.hpp"
#include "centibots/spare/topo_graph.hpp"

namespace centibots::spare {

struct VertexVisibility {
  std::vector<std::vector<int>> sees;  ///< sees[v]: vertices u != v that v sees
  std::vector<int> region_cells;       ///< cells in each vertex's region
};

VertexVisibility vertex_visibility(const OccupancyGrid& grid, const TopoGraph& tg, double range_m,
                                   double min_seen_fraction = 0.8);

}  // namespace centibots::spare
