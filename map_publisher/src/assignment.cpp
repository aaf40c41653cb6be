#include "centibots/mapping/assignment.hpp"

#include <limits>

namespace centibots::mapping {

double frontier_utility(const Frontier& f, double resolution_m, const AssignmentParams& p) {
  return p.base_utility_m + p.size_weight * f.size * resolution_m;
}

void discount_near(const std::vector<Frontier>& frontiers, const Eigen::Vector2d& claimed_m,
                   std::vector<double>& utility, const AssignmentParams& p) {
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    const double d = (frontiers[i].goal_m - claimed_m).norm();
    if (d < p.discount_range_m) utility[i] *= d / p.discount_range_m;  // (1 - P(d))
  }
}

std::vector<std::optional<int>> assign_frontiers(
    const std::vector<Frontier>& frontiers,
    const std::vector<std::vector<std::optional<double>>>& costs_m, double resolution_m,
    const AssignmentParams& p) {
  std::vector<double> utility(frontiers.size());
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    utility[i] = frontier_utility(frontiers[i], resolution_m, p);
  }
  std::vector<std::optional<int>> out(costs_m.size());
  for (std::size_t round = 0; round < costs_m.size(); ++round) {
    double best = -std::numeric_limits<double>::infinity();
    std::optional<std::size_t> best_r;
    std::size_t best_f = 0;
    for (std::size_t r = 0; r < costs_m.size(); ++r) {
      if (out[r]) continue;
      for (std::size_t f = 0; f < frontiers.size() && f < costs_m[r].size(); ++f) {
        if (!costs_m[r][f]) continue;
        const double score = utility[f] - p.cost_weight * *costs_m[r][f];
        if (score > best) {
          best = score;
          best_r = r;
          best_f = f;
        }
      }
    }
    if (!best_r) break;
    out[*best_r] = static_cast<int>(best_f);
    discount_near(frontiers, frontiers[best_f].goal_m, utility, p);
  }
  return out;
}

}  // namespace centibots::mapping
