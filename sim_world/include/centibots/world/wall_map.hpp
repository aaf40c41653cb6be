#pragma once
// The static geometry of the true building: which cells block, discs against walls, rays.
// One predicate everywhere: a cell blocks when it is not free (occupied or unknown) or lies
// outside the grid, so a robot can never leave the map or drive into unmapped space, and the
// laser, the camera and the radio all see the same walls.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"
#include "centibots/world/huge_page_allocator.hpp"

namespace centibots::world {

class WallMap {
 public:
  explicit WallMap(const OccupancyGrid& grid);

  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] double resolution_m() const { return grid_.resolution_m(); }
  [[nodiscard]] bool blocked(CellIndex c) const {
    return !grid_.in_bounds(c) || blocked_[padded_index(c)] != 0;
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
  /// Inline: most robots are in open space on most ticks, where this is one lookup.
  [[nodiscard]] bool disc_overlaps_wall(const Eigen::Vector2d& p_m, double radius_m,
                                        CellIndex* hint = nullptr) const {
    CellIndex c;
    if (!cell_on_grid(p_m, c)) return true;
    if (block_bound_m(c) >= radius_m) return false;  // open space: one cached lookup
    return disc_overlaps_wall_near(p_m, radius_m, c, hint);
  }

  /// Distance along the ray from `origin` at `angle` to the first blocked cell, at most
  /// `max_range_m` (Amanatides & Woo 1987 grid traversal). 0 when the origin cell blocks.
  [[nodiscard]] double cast_ray(const Eigen::Vector2d& origin_m, double angle_rad,
                                double max_range_m) const;
  /// The same along a unit direction vector.
  [[nodiscard]] double cast_ray(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& dir,
                                double max_range_m) const;
  /// cast_ray from one origin along each of `dirs` into `ranges_m` (same size, else
  /// std::invalid_argument), the same values ray by ray. The rays advance together, a step of each in turn, and each step's
  /// clearance cell is prefetched for all of them first: a scan's lookups are scattered over
  /// a map far larger than the cache, and this way their misses overlap instead of queueing
  /// one behind the other along each ray (a laser scan is 181 rays).
  void cast_rays(const Eigen::Vector2d& origin_m, std::span<const Eigen::Vector2d> dirs,
                 double max_range_m, std::span<double> ranges_m) const;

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
  /// Whether p lies on the grid, and then its cell: grid_.cell_at(p) and in_bounds() without
  /// the two floor() calls (on the grid the offsets are >= 0, where truncation is floor).
  /// The collision check and every laser ray step start with this.
  [[nodiscard]] bool cell_on_grid(const Eigen::Vector2d& p_m, CellIndex& c) const {
    const Eigen::Vector2d rel = (p_m - grid_.origin_m()) / grid_.resolution_m();
    if (!(rel.x() >= 0.0 && rel.y() >= 0.0 && rel.x() < static_cast<double>(grid_.width()) &&
          rel.y() < static_cast<double>(grid_.height()))) {
      return false;
    }
    c = {static_cast<int>(rel.x()), static_cast<int>(rel.y())};
    return true;
  }
  /// One step of cast_ray from distance `t` along the ray: a jump through open space or a
  /// short exact walk. True when the ray has ended, its range then in `t`.
  bool ray_step(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& dir, double max_range_m,
                double& t) const;
  /// Starts loading the memory the next ray_step from `t` reads first.
  void prefetch_ray_step(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& dir,
                         double t) const;
  /// disc_overlaps_wall past the open-space test; `c` is p's (in-bounds) cell.
  bool disc_overlaps_wall_near(const Eigen::Vector2d& p_m, double radius_m, CellIndex c,
                               CellIndex* hint) const;
  template <class Visit>
  void traverse(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, Visit&& visit) const {
    traverse(a_m, b_m, grid_.cell_at(a_m), visit);
  }
  /// The same when a's cell is known.
  template <class Visit>
  void traverse(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, CellIndex a_cell,
                Visit&& visit) const;

  /// Index into blocked_ of a cell on the grid or in the border ring around it.
  [[nodiscard]] std::size_t padded_index(CellIndex c) const {
    return static_cast<std::size_t>(c.y + 1) * padded_width_ + static_cast<std::size_t>(c.x + 1);
  }
  /// blocked() for a cell on the grid or at most one cell off it, without the bounds test:
  /// a grid traversal that starts on the grid and stops at the first blocked cell never
  /// goes further (it moves one 4-neighbour at a time and the border ring blocks).
  [[nodiscard]] bool blocked_near_grid(CellIndex c) const { return blocked_[padded_index(c)] != 0; }

  OccupancyGrid grid_;
  std::size_t padded_width_;
  /// 1 for a blocked cell, row-major over the grid plus a blocked ring one cell wide
  std::vector<std::uint8_t, HugePageAllocator<std::uint8_t>> blocked_;
  /// distance from each cell centre to the nearest blocked cell centre (the grid border
  /// counting as blocked), millimetres rounded down, saturating; 0 exactly for blocked
  /// cells. 16 bits keep the hot collision lookup in cache. Stored block by block (see
  /// clearance_index): a ray's or a disc's successive lookups are a few cells apart in any
  /// direction, and a block is two cache lines, where a row of a 2000-cell map is 4 kB.
  std::vector<std::uint16_t, HugePageAllocator<std::uint16_t>> center_clearance_mm_;
  /// the minimum of center_clearance_mm_ over each kBlock x kBlock block: a bound that holds
  /// for every point of the block and fits in cache (150 kB for a 2000 x 2300 map)
  static constexpr int kBlock = 8;
  int blocks_x_ = 1;
  std::vector<std::uint16_t> block_clearance_mm_;
  /// resolution * sqrt(2): a cell's diagonal, the slack between cell-centre distances and
  /// distances from any point of a cell
  double diagonal_m_ = 0.0;
  /// lower bound on the distance from any point of cell c's block to a blocked square, m;
  /// c must be in bounds
  [[nodiscard]] double block_bound_m(CellIndex c) const {
    return 1e-3 * block_clearance_mm_[block_of(c)] - diagonal_m_;
  }
  /// index into center_clearance_mm_ of in-bounds cell c: its block's kBlock x kBlock
  /// cells are contiguous, row-major inside the block
  [[nodiscard]] std::size_t clearance_index(CellIndex c) const {
    constexpr unsigned kMask = kBlock - 1;
    return block_of(c) * (kBlock * kBlock) +
           static_cast<std::size_t>((static_cast<unsigned>(c.y) & kMask) * kBlock +
                                    (static_cast<unsigned>(c.x) & kMask));
  }
  /// index into block_clearance_mm_ of in-bounds cell c (unsigned division: a shift)
  [[nodiscard]] std::size_t block_of(CellIndex c) const {
    return static_cast<std::size_t>(static_cast<unsigned>(c.y) / kBlock) *
               static_cast<std::size_t>(blocks_x_) +
           static_cast<std::size_t>(static_cast<unsigned>(c.x) / kBlock);
  }
};

}  // namespace centibots::world
