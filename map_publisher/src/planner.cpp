#include "centibots/mapping/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace centibots::mapping {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

/// Move k from c is allowed: target free and, for diagonals, both side cells free.
bool can_move(const OccupancyGrid& g, CellIndex c, int k) {
  const CellIndex m{c.x + kDx[k], c.y + kDy[k]};
  if (!g.is_free(m)) return false;
  if (k >= 4) return g.is_free({c.x + kDx[k], c.y}) && g.is_free({c.x, c.y + kDy[k]});
  return true;
}

struct Node {
  float key;
  std::size_t index;
  bool operator>(const Node& o) const { return key > o.key; }
};
using MinQueue = std::priority_queue<Node, std::vector<Node>, std::greater<>>;

/// Weights >= 1 keep the octile heuristic admissible.
float weight_of(std::span<const float> w, std::size_t i) { return w.empty() ? 1.0f : w[i]; }

void check_weights(const OccupancyGrid& grid, std::span<const float> w, const char* who) {
  if (!w.empty() && w.size() != grid.cell_count()) {
    throw std::invalid_argument(std::string(who) + ": cell_weight has " + std::to_string(w.size()) +
                                " values for " + std::to_string(grid.cell_count()) + " cells");
  }
}

}  // namespace

bool CostField::reachable(const OccupancyGrid& g, CellIndex c) const {
  return g.in_bounds(c) && std::isfinite(cost_m[g.index(c)]);
}

std::optional<CellIndex> snap_to_free(const OccupancyGrid& grid, CellIndex c, int radius) {
  if (grid.is_free(c)) return c;
  std::optional<CellIndex> best;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 < best_d2 && grid.is_free({c.x + dx, c.y + dy})) {
        best_d2 = d2;
        best = CellIndex{c.x + dx, c.y + dy};
      }
    }
  }
  return best;
}

CostField cost_field(const OccupancyGrid& grid, CellIndex start, int snap_radius_cells,
                     float max_cost_m, std::span<const float> cell_weight) {
  check_weights(grid, cell_weight, "cost_field");
  CostField field{std::vector<float>(grid.cell_count(), kInf)};
  const auto s = snap_to_free(grid, start, snap_radius_cells);
  if (!s) return field;
  const float res = static_cast<float>(grid.resolution_m());
  const float step[8] = {res, res, res, res, res * 1.41421356f, res * 1.41421356f,
                         res * 1.41421356f, res * 1.41421356f};
  MinQueue q;
  field.cost_m[grid.index(*s)] = 0.0f;
  q.push({0.0f, grid.index(*s)});
  while (!q.empty()) {
    const Node n = q.top();
    q.pop();
    if (n.key > field.cost_m[n.index]) continue;
    const CellIndex c = grid.cell_of_index(n.index);
    for (int k = 0; k < 8; ++k) {
      if (!can_move(grid, c, k)) continue;
      const std::size_t j = grid.index({c.x + kDx[k], c.y + kDy[k]});
      const float nd = n.key + step[k] * weight_of(cell_weight, j);
      if (nd < field.cost_m[j] && nd <= max_cost_m) {
        field.cost_m[j] = nd;
        q.push({nd, j});
      }
    }
  }
  return field;
}

std::optional<std::vector<Eigen::Vector2d>> astar(const OccupancyGrid& grid, CellIndex start,
                                                  CellIndex goal, int snap_radius_cells,
                                                  std::span<const float> cell_weight) {
  check_weights(grid, cell_weight, "astar");
  const auto s = snap_to_free(grid, start, snap_radius_cells);
  if (!s || !grid.is_free(goal)) return std::nullopt;
  const std::size_t n = grid.cell_count();
  std::vector<float> g(n, kInf);
  std::vector<std::uint32_t> parent(n, std::numeric_limits<std::uint32_t>::max());
  const float res = static_cast<float>(grid.resolution_m());
  // Octile distance: admissible and consistent for 8-connected moves.
  auto h = [&](CellIndex c) {
    const float dx = static_cast<float>(std::abs(c.x - goal.x));
    const float dy = static_cast<float>(std::abs(c.y - goal.y));
    return res * (std::max(dx, dy) + 0.41421356f * std::min(dx, dy));
  };
  MinQueue q;
  const std::size_t si = grid.index(*s), gi = grid.index(goal);
  g[si] = 0.0f;
  q.push({h(*s), si});
  while (!q.empty()) {
    const Node nd = q.top();
    q.pop();
    if (nd.index == gi) break;
    const CellIndex c = grid.cell_of_index(nd.index);
    if (nd.key > g[nd.index] + h(c) + 1e-4f) continue;
    for (int k = 0; k < 8; ++k) {
      if (!can_move(grid, c, k)) continue;
      const CellIndex m{c.x + kDx[k], c.y + kDy[k]};
      const std::size_t j = grid.index(m);
      const float ng = g[nd.index] + (k < 4 ? res : res * 1.41421356f) * weight_of(cell_weight, j);
      if (ng < g[j]) {
        g[j] = ng;
        parent[j] = static_cast<std::uint32_t>(nd.index);
        q.push({ng + h(m), j});
      }
    }
  }
  if (!std::isfinite(g[gi])) return std::nullopt;
  std::vector<Eigen::Vector2d> path;
  for (std::size_t i = gi;; i = parent[i]) {
    path.push_back(grid.cell_center(grid.cell_of_index(i)));
    if (i == si) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Eigen::Vector2d> thin_path(const std::vector<Eigen::Vector2d>& path, double stride_m) {
  std::vector<Eigen::Vector2d> out;
  if (path.empty()) return out;
  double since = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    since += (path[i] - path[i - 1]).norm();
    if (since >= stride_m || i + 1 == path.size()) {
      out.push_back(path[i]);
      since = 0.0;
    }
  }
  if (out.empty()) out.push_back(path.back());
  return out;
}

}  // namespace centibots::mapping
