#pragma once
// Coordinated frontier assignment (Burgard, Moors, Stachniss & Schneider, "Coordinated
// multi-robot exploration", IEEE T-RO 2005): a frontier's utility drops once a nearby one is
// assigned, because the robot sent there will probably see it too; each robot takes the
// frontier with the best utility minus travel cost. The result is that mappers spread out
// instead of chasing the same frontier (the Centibots mappers coordinated decision-
// theoretically too, Ko et al. 2003).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "centibots/mapping/frontier.hpp"

namespace centibots::mapping {

struct AssignmentParams {
  /// value of any frontier, metres of travel it is worth (lets a far free frontier beat a
  /// near one that another robot already covers)
  double base_utility_m = 10.0;
  /// extra utility per metre of frontier length
  double size_weight = 0.5;
  /// metres of utility lost per metre of travel
  double cost_weight = 1.0;
  /// Burgard's visibility probability P(d) = 1 - d / discount_range_m falls to 0 here
  /// (about the laser's usable range)
  double discount_range_m = 8.0;
};

/// Undiscounted utility of a frontier on a grid of `resolution_m`.
double frontier_utility(const Frontier& f, double resolution_m, const AssignmentParams& p);

/// Multiplies `utility[i]` by (1 - P(distance from frontier i to `claimed_m`)).
void discount_near(const std::vector<Frontier>& frontiers, const Eigen::Vector2d& claimed_m,
                   std::vector<double>& utility, const AssignmentParams& p);

/// Central greedy assignment: repeatedly picks the (robot, frontier) pair with the best
/// utility - cost_weight * cost among unassigned robots, then discounts frontiers near it.
/// costs_m[r][f]: travel cost of robot r to frontier f, nullopt when unreachable.
/// Returns per robot the frontier index, nullopt when it has none reachable.
std::vector<std::optional<int>> assign_frontiers(
    const std::vector<Frontier>& frontiers,
    const std::vector<std::vector<std::optional<double>>>& costs_m, double resolution_m,
    const AssignmentParams& p = {});

}  // namespace centibots::mapping
