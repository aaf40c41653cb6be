#include "centibots/robot/sweep_view.hpp"

#include <algorithm>
#include <cmath>

namespace centibots::robot {
namespace {
/// Rays from the node (every 5 degrees) and the spacing of samples along each: enough to tell
/// a wall between the two places from a view through the same door, at a cost of a few
/// thousand line-of-sight checks, paid once when a drive gives up.
constexpr int kRays = 72;
constexpr double kSampleSpacingM = 0.2;
}  // namespace

bool in_straight_sight(const PathPlanner& planner, const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) {
  const auto a = planner.free_cell_near(a_m);
  const auto b = planner.free_cell_near(b_m);
  return a && b && planner.line_of_sight(*a, *b);
}

double shared_sweep_view(const PathPlanner& planner, const Eigen::Vector2d& here_m,
                         const Eigen::Vector2d& node_m, double range_m) {
  const auto here = planner.free_cell_near(here_m);
  const auto node = planner.free_cell_near(node_m);
  if (!here || !node || range_m <= 0.0) return 0.0;
  const OccupancyGrid& grid = planner.grid();
  const Eigen::Vector2d from = grid.cell_center(*node);
  const Eigen::Vector2d eye = grid.cell_center(*here);
  const double step_m = std::max(kSampleSpacingM, grid.resolution_m());
  int samples = 0;
  int seen = 0;
  const auto look = [&](const Eigen::Vector2d& p, CellIndex c) {
    ++samples;
    if ((p - eye).norm() <= range_m && planner.line_of_sight(*here, c)) ++seen;
  };
  look(from, *node);
  for (int k = 0; k < kRays; ++k) {
    const double a = 2.0 * M_PI * k / kRays;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    for (double t = step_m; t <= range_m; t += step_m) {
      const Eigen::Vector2d p = from + t * dir;
      const CellIndex c = grid.cell_at(p);
      if (!grid.is_free(c)) break;  // the node's view ends at the first wall
      look(p, c);
    }
  }
  return static_cast<double>(seen) / samples;
}

}  // namespace centibots::robot
