#pragma once
// PNG drawings over the map, like the paper's figures 4-7: the skeleton (fig. 4), the TG with
// room/corridor colours (fig. 5), the skeleton component of each edge (fig. 6), the added
// vertices (fig. 7), and placements with the backbone and articulation points.
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"
#include "centibots/spare/skeleton.hpp"
#include "centibots/spare/topo_graph.hpp"

namespace centibots::spare {

enum class Figure {
  kSkeleton,    ///< fig. 4: map and skeleton cells
  kGraph,       ///< fig. 5: TG, corridor edges blue, room edges green, junction/end vertices
  kComponents,  ///< fig. 6: each edge's skeleton component in its own colour
  kAdded,       ///< fig. 7: TG with the added vertices highlighted
  kPlacements,  ///< placements (red discs), backbone (orange), articulation points (purple)
};

struct DrawRequest {
  Figure figure = Figure::kGraph;
  const Skeleton* skeleton = nullptr;    ///< needed by kSkeleton
  const TopoGraph* graph = nullptr;      ///< needed by all but kSkeleton
  const GraphFacts* facts = nullptr;     ///< articulation points for kPlacements
  std::vector<int> placements;           ///< allocated vertices for kPlacements
  std::vector<int> backbone;             ///< BB vertices for kPlacements
  std::optional<Eigen::Vector2d> ooi_m;  ///< drawn as a pink square
  std::optional<Eigen::Vector2d> command_center_m;  ///< drawn as a black square
  /// pixels per grid cell (small maps read better enlarged); 0 picks one for ~1600 px
  int scale = 0;
};

/// Writes the drawing; an error message naming the file on failure.
std::optional<std::string> draw_png(const OccupancyGrid& grid, const DrawRequest& request,
                                    const std::string& path);

}  // namespace centibots::spare
