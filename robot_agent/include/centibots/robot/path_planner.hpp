#pragma once
// The robot's own path planner: A* on the inflated occupancy grid (8-connected, octile
// heuristic, no corner cutting), then string pulling into a few waypoints whose segments keep
// the body as clear of the walls as the cell path does. The paper's robots planned on the map
// they had built (section 3); the twin gives them the true map, inflated by the body radius.
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"

namespace centibots::robot {

enum class PlanErrorCode : std::uint8_t {
  kStartBlocked,  ///< no free cell near the start (the robot is inside an inflated wall)
  kGoalBlocked,   ///< no free cell near the goal
  kNoPath,        ///< start and goal are in different free components
  kCancelled,     ///< the cancel callback said stop
  kDeadline,      ///< the deadline passed before a path was found
};
struct PlanError {
  PlanErrorCode code = PlanErrorCode::kNoPath;
  std::string message;
};

struct PlanStop {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::function<bool()> cancel;
};

/// Something the map does not show that a plan should keep clear of: in practice another
/// robot the bumper ran into (a guard holding its post in a corridor, a jam in a doorway).
/// `radius_m` already includes this robot's own radius, as the inflated grid does for walls.
struct PlanObstacle {
  Eigen::Vector2d center_m;
  double radius_m = 0.5;
};

struct PlannedPath {
  std::vector<Eigen::Vector2d> cells_m;    ///< every cell centre, start to goal
  std::vector<Eigen::Vector2d> waypoints_m;  ///< simplified; the last one is the goal
  double length_m = 0.0;                     ///< of the cell path
};

class PathPlanner {
 public:
  /// `inflated` must already be inflated by the body radius (common/inflation.hpp).
  explicit PathPlanner(OccupancyGrid inflated, double snap_radius_m = 0.5);
  /// A start or goal on an inflated cell is moved to the nearest free cell within
  /// snap_radius_m (robots graze walls; SPARE vertices may sit close to one).
  [[nodiscard]] Expected<PlannedPath, PlanError> plan(const Eigen::Vector2d& start_m,
                                                      const Eigen::Vector2d& goal_m,
                                                      const PlanStop& stop = {}) const;
  /// The same, keeping clear of `avoid` (an obstacle over the start or the goal is ignored:
  /// the robot cannot leave the one and must still reach the other).
  [[nodiscard]] Expected<PlannedPath, PlanError> plan(const Eigen::Vector2d& start_m,
                                                      const Eigen::Vector2d& goal_m,
                                                      const std::vector<PlanObstacle>& avoid,
                                                      const PlanStop& stop = {}) const;
  /// The free cell nearest `p_m` (within `max_shift_m`, in straight sight of it) that touches
  /// the inflated walls: where a robot that stays put (a guard on its post) parks so that the
  /// others can pass it in a corridor. Nullopt when there is none.
  [[nodiscard]] std::optional<Eigen::Vector2d> wall_side_spot(const Eigen::Vector2d& p_m,
                                                              double max_shift_m) const;
  /// The free cell at `p_m`, or the nearest one within snap_radius_m (a robot grazing a wall
  /// stands on an inflated cell); nullopt when there is none.
  [[nodiscard]] std::optional<CellIndex> free_cell_near(const Eigen::Vector2d& p_m) const {
    return snap(grid_.cell_at(p_m));
  }
  /// True for a free cell with an inflated wall (or the map's edge) beside it.
  [[nodiscard]] bool against_wall(CellIndex c) const {
    if (!grid_.in_bounds(c)) return false;
    const std::size_t i = padded(c);
    const auto row = static_cast<std::size_t>(stride_);
    return free_[i] != 0 && (free_[i - 1] == 0 || free_[i + 1] == 0 || free_[i - row] == 0 || free_[i + row] == 0);
  }
  /// True when the straight segment crosses only free cells.
  [[nodiscard]] bool line_of_sight(CellIndex a, CellIndex b) const;
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  /// No plan from p to g is shorter than this: the straight line, less the snaps of both
  /// ends to free cells, at the grid's diagonal step (14 for 10 sqrt 2).
  [[nodiscard]] double shortest_possible_m(const Eigen::Vector2d& p, const Eigen::Vector2d& g) const {
    const double slack_m = 2.0 * (snap_cells_ + 1) * grid_.resolution_m();
    return 0.98 * std::max(0.0, (p - g).norm() - slack_m);
  }
  /// The room at a point, m: the least distance from any of the four cell centres around it
  /// to the nearest inflated wall cell's centre (0 when one of them is a wall cell: then the
  /// point is not safe for the body; a resolution or more: safe).
  [[nodiscard]] double point_room_m(const Eigen::Vector2d& p_m) const;
  /// Corners are rounded into arcs where there is room for them: the arc's chords keep at
  /// least this much room, m (one cell safe for the body, one more for the follower's
  /// waypoint tolerance).
  static constexpr double kArcRoomCells = 2.0;
  /// Turn per arc chord, rad: the follower takes a point of a curve at full speed below 20 deg.
  static constexpr double kArcStepRad = 15.0 * M_PI / 180.0;
  /// Arc radii tried, m: from the largest down by a fifth each time. At 0.75 m/s and 70 % of
  /// 1.75 rad/s a curve of 0.6 m is taken at full speed; larger ones only lengthen the path.
  static constexpr double kMaxArcRadiusM = 0.9;
  static constexpr double kMinArcRadiusM = 0.45;
  static constexpr double kEnoughArcRadiusM = 0.6;
  /// A corner whose inner side has no room for an arc may be moved this far outward, m, in
  /// steps of a cell (the string-pulled path hugs the inner corner).
  static constexpr double kMaxCornerPushM = 0.8;
  /// Plans asked for and plans that failed (diagnostics; not thread-safe).
  [[nodiscard]] std::size_t plans() const { return plans_; }
  [[nodiscard]] std::size_t failures() const { return failures_; }

 private:
  [[nodiscard]] std::optional<CellIndex> snap(CellIndex c) const;
  /// Index into the padded free mask (a one-cell blocked border: no bounds checks in A*).
  [[nodiscard]] std::size_t padded(CellIndex c) const {
    return static_cast<std::size_t>(c.y + 1) * static_cast<std::size_t>(stride_) + static_cast<std::size_t>(c.x + 1);
  }
  [[nodiscard]] CellIndex unpadded(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(stride_)) - 1,
            static_cast<int>(i / static_cast<std::size_t>(stride_)) - 1};
  }
  [[nodiscard]] Expected<PlannedPath, PlanError> search(const Eigen::Vector2d& start_m,
                                                        const Eigen::Vector2d& goal_m,
                                                        const std::vector<PlanObstacle>& avoid,
                                                        const PlanStop& stop) const;
  /// String pulling's test: every point of the segment a-b has the four cell centres around
  /// it free (and off this plan's obstacles when asked). On a grid inflated by the body
  /// radius plus a margin, a point between four free cell centres keeps at least the
  /// clearance a free cell centre keeps; a point merely inside a free cell does not: the
  /// cell-by-cell check let shortcuts graze wall corners (issue 5: 5.5 % of the planned paths
  /// passed closer to a wall than the body radius; 16 of 27 legs that bumped a wall in
  /// path_clearance --drive, and most of the 25 stalls).
  [[nodiscard]] bool body_clear(CellIndex a, CellIndex b, bool with_obstacles) const;
  /// An arc of chords rounding one corner, and its radius (no points: none fits).
  struct Arc {
    std::vector<Eigen::Vector2d> points;
    double radius_m = 0.0;
  };
  /// The largest arc (of kMaxArcRadiusM down to kMinArcRadiusM, above above_m) rounding
  /// from -> corner -> next whose chords keep kArcRoomCells of room; `last`: next is the
  /// path's end (the arc may take most of that leg). Nullopt when the turn is no corner to
  /// round (too slight, or too sharp for an arc).
  [[nodiscard]] std::optional<Arc> corner_arc(const Eigen::Vector2d& from, const Eigen::Vector2d& corner,
                                              const Eigen::Vector2d& next, bool last, double above_m,
                                              bool with_obstacles) const;
  /// Rounds the corners of start -> waypoints into arcs of chords where there is room.
  [[nodiscard]] std::vector<Eigen::Vector2d> round_corners(const Eigen::Vector2d& start_m,
                                                           const std::vector<Eigen::Vector2d>& wps,
                                                           bool with_obstacles) const;
  /// True when every point of the segment (quarter-cell steps) has at least `room_cells` of room
  /// and lies off this plan's obstacles when asked.
  [[nodiscard]] bool segment_has_room(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double room_cells,
                                      bool with_obstacles) const;
  OccupancyGrid grid_;
  int snap_cells_;
  int stride_;                  ///< padded row length: width + 2
  std::vector<std::uint8_t> free_;  ///< 1 where free, padded by a blocked border
  std::vector<std::uint8_t> square_free_;  ///< [padded(x, y)]: cells (x..x+1, y..y+1) all free
  /// Blocked cells of the padded mask before each (x, y), summed over rows and columns (an
  /// integral image, one row and column larger): a rectangle's count in four look-ups.
  std::vector<std::int32_t> blocked_sum_;
  /// True when every cell of the rectangle [x0, x1] x [y0, y1] (grid cells) is free.
  [[nodiscard]] bool all_free(int x0, int y0, int x1, int y1) const;
  std::vector<float> room_;         ///< room in cells, padded like free_ (0 on the border)
  /// [padded(x, y)]: how far, in cells of Chebyshev distance, the nearest cell that fails a
  /// test lies (0 on such a cell; the blocked border fails every test): every cell nearer
  /// passes. body_clear and segment_has_room skip the samples that look only at such cells.
  using Reach = std::vector<std::uint16_t>;
  [[nodiscard]] Reach chebyshev_reach(const std::vector<std::uint8_t>& passes) const;
  Reach free_reach_;   ///< the test: free
  Reach room1_reach_;  ///< the test: room of one cell (segment_has_room's 1.0)
  Reach arc_reach_;    ///< the test: room of kArcRoomCells
  /// How many samples from one at (ux, uy) (cell coordinates, cell centres on the integers),
  /// each at most `step` cells on from the last in x and in y, look only at cells of the
  /// Chebyshev ball `reach` and this plan's obstacles leave clear (0: not even this one).
  [[nodiscard]] int samples_sure(double ux, double uy, double step, const Reach& reach, bool with_obstacles) const;
  /// This plan's obstacles as marked in blocked_: centre cell and radius r (every marked cell
  /// is within r of the centre in x and in y).
  struct Marked {
    int x, y, r;
  };
  mutable std::vector<Marked> marked_;
  mutable std::size_t plans_ = 0;
  /// A* per cell, side by side (one cache line for the tests of a neighbour and the write of
  /// the step that reached it).
  struct Node {
    /// 2 generation_: open this plan; 2 generation_ + 1: closed; kWallStamp: not free, ever
    /// (the one test of a neighbour, free_ unread).
    std::uint32_t stamp = 0;
    std::int32_t cost = 0;     ///< g in tenths of a cell
    std::int32_t parent = -1;  ///< padded index of the cell it was reached from
  };
  static constexpr std::uint32_t kWallStamp = std::numeric_limits<std::uint32_t>::max();
  mutable std::vector<Node> node_;
  /// An open-list entry: the padded index and its cell (no division by the row length).
  struct Open {
    std::int32_t i, x, y;
  };
  /// A bucket of the open list: a stack whose storage only grows (push_back, called out of
  /// line, took a twentieth of the twin's run).
  struct Bucket {
    std::vector<Open> items;
    std::size_t size = 0;
    __attribute__((always_inline)) void push(const Open& e) {
      if (size == items.size()) [[unlikely]]
        grow();
      items[size++] = e;
    }
    __attribute__((noinline)) void grow() { items.resize(2 * size + 64); }
  };
  mutable std::vector<Bucket> buckets_;  ///< the open list's ring
  mutable std::vector<std::uint32_t> blocked_;  ///< == generation_: under an obstacle this plan
  mutable std::uint32_t generation_ = 0;
  mutable std::size_t failures_ = 0;
};

}  // namespace centibots::robot
