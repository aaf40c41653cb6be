#pragma once
// Occupancy grid -> skeleton -> topological graph TG (paper, section 3.1, steps 1-4 and the
// topological typing; section 3.2, the vertices added along each edge).
#include <optional>

#include "centibots/common/config.hpp"
#include "centibots/common/expected.hpp"
#include "centibots/spare/errors.hpp"
#include "centibots/spare/skeleton.hpp"
#include "centibots/spare/topo_graph.hpp"

namespace centibots::spare {

struct TgOptions {
  double robot_radius_m = 0.2;  ///< skeleton cells with less clearance are removed
  /// camera range R; extra vertices are spaced extra_vertex_spacing_ratio x R along edges
  double sensor_range_m = 5.0;
  double extra_vertex_spacing_ratio = 0.5;
  double merge_length_m = 0.6;      ///< vertices joined by a shorter edge are merged
  /// dead ends hanging off a junction are removed when shorter than
  /// max(spur_min_length_m, spur_clearance_ratio x the junction's clearance): they do not
  /// leave the junction's free disc (room-corner diagonals, wall bumps)
  double spur_min_length_m = 0.6;
  double spur_clearance_ratio = 1.0;
  /// maps finer than this are coarsened for the skeleton (conservatively: a coarse cell is
  /// free only when all its cells are); the TG keeps world coordinates and input-grid cells
  double working_resolution_m = 0.1;
  /// corridor typing: chains of aligned edges with this half-width and length
  double corridor_half_width_min_m = 0.45;
  double corridor_half_width_max_m = 1.6;
  double corridor_min_length_m = 8.0;
  std::optional<double> skeleton_separation_ratio;  ///< see SkeletonOptions
  /// completeness (paper, 3.1, constraint 3): where no vertex sees the floor within
  /// sensor_range_m, vertices are added off the skeleton, linked by a straight edge to a
  /// vertex in line of sight, until at most this fraction of the free cells is unseen
  double max_unseen_fraction = 0.005;
  int max_coverage_vertices = 200;
  double skeleton_min_separation_cells = 2.5;
};

void read_config(ConfigReader& reader, TgOptions& options);
void validate(const TgOptions& options, const std::string& path, ConfigErrors& errors);

struct TgBuild {
  OccupancyGrid work_grid;    ///< the grid the skeleton was computed on (maybe coarsened)
  Skeleton skeleton;          ///< on work_grid, after the clearance and reachability filters
  TopoGraph graph;            ///< final TG, with the added vertices
  int identified_vertices = 0;  ///< before filtering (step 1)
  int filtered_vertices = 0;    ///< after merging and filtering, before adding vertices
  int coverage_vertices = 0;    ///< added for completeness
  double unseen_fraction = 0.0; ///< free cells (robot-reachable) no vertex sees
};

/// `start_m` (the robots' start or command centre) selects the free space the robots can
/// reach; without it the largest skeleton component is kept.
Expected<TgBuild, SpareError> build_topo_graph(const OccupancyGrid& grid, const TgOptions& options,
                                              const std::optional<Eigen::Vector2d>& start_m = std::nullopt,
                                              const CancelFn& cancel = {});

}  // namespace centibots::spare
