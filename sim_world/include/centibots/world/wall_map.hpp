#pragma once
// The static geometry of the true building: which cells block, discs against walls, rays.
// One predicate everywhere: a cell blocks when it is not free (occupied or unknown) or lies
// outside the grid, so a robot can never leave the map or drive into unmapped space, and the
// laser, the camera and the radio all see the same walls.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::world {

class WallMap {
 public:
  explicit WallMap(const OccupancyGrid& grid);

  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] double resolution_m() const { return grid_.resolution_m(); }
  [[nodiscard]] bool blocked(CellIndex c) const {
    return !grid_.in_bounds(c) || blocked_[grid_.index(c)] != 0;
  }
  [[nodiscard]] bool blocked_at(const Eigen::Vector2d& p_m) const {
    return blocked(grid_.cell_at(p_m));
  }

  /// Distance from the centre of cell `c` to the nearest blocked cell centre, metres
  /// (exact Euclidean distance transform; the grid border counts as blocked).
  [[nodiscard]] double center_clearance_m(CellIndex c) const;

  /// True when a disc of radius r centred at p overlaps (not merely touches) a blocked cell.
  /// Fast path: the distance transform proves most positions clear; near walls the cells
  /// under the disc are checked exactly.
  /// `hint` (optional, in/out): a blocked cell tried first, which rejects a robot pressed
  /// against a wall in one test; set to the blocked cell found when the disc overlaps.
  [[nodiscard]] bool disc_overlaps_wall(const Eigen::Vector2d& p_m, double radius_m,
                                        CellIndex* hint = nullptr) const;

  /// Distance along the ray from `origin` at `angle` to the first blocked cell, at most
  /// `max_range_m` (Amanatides & Woo 1987 grid traversal). 0 when the origin cell blocks.
  [[nodiscard]] double cast_ray(const Eigen::Vector2d& origin_m, double angle_rad,
                                double max_range_m) const;
  /// The same along a unit direction vector.
  [[nodiscard]] double cast_ray(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& dir,
                                double max_range_m) const;

  /// True when the segment a-b crosses no blocked cell.
  [[nodiscard]] bool line_of_sight(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) const;

  /// Number of walls the segment a-b crosses: maximal runs of consecutive blocked cells
  /// along its traversal, so a thick wall counts once. Stops counting above `cap`.
  [[nodiscard]] int walls_crossed(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m,
                                  int cap = 1 << 20) const;

  /// Cells whose centre has at least `clearance_m` to every blocked cell and that are
  /// 4-connected to `start` through such cells (what a disc of that radius can reach,
  /// conservatively). Returns one flag per grid cell; empty when the start is not clear.
  [[nodiscard]] std::vector<std::uint8_t> reachable_cells(const Eigen::Vector2d& start_m,
                                                          double clearance_m) const;

 private:
  template <class Visit>
  void traverse(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, Visit&& visit) const;

  OccupancyGrid grid_;
  std::vector<std::uint8_t> blocked_;
  /// distance from each cell centre to the nearest blocked cell centre (the grid border
  /// counting as blocked), millimetres rounded down, saturating; 0 exactly for blocked
  /// cells. 16 bits keep the hot collision lookup in cache.
  std::vector<std::uint16_t> center_clearance_mm_;
  /// the minimum of center_clearance_mm_ over each kBlock x kBlock block: a bound that holds
  /// for every point of the block and fits in cache (150 kB for a 2000 x 2300 map)
  static constexpr int kBlock = 8;
  int blocks_x_ = 1;
  std::vector<std::uint16_t> block_clearance_mm_;
  /// lower bound on the distance from any point of cell c's block to a blocked square, m
  [[nodiscard]] double block_bound_m(CellIndex c) const {
    const auto b = static_cast<std::size_t>(c.y / kBlock) * static_cast<std::size_t>(blocks_x_) +
                   static_cast<std::size_t>(c.x / kBlock);
    return 1e-3 * block_clearance_mm_[b] - grid_.resolution_m() * M_SQRT2;
  }
};

}  // namespace centibots::world
