#include "centibots/mapping/map_quality.hpp"

#include <vector>

namespace centibots::mapping {

Expected<MapQuality, std::string> evaluate_map(const OccupancyGrid& map, const OccupancyGrid& truth,
                                               const Eigen::Vector2d& start_m) {
  const CellIndex start = truth.cell_at(start_m);
  if (!truth.is_free(start)) return unexpected(std::string("evaluate_map: start is not on free truth"));
  std::vector<std::uint8_t> reach(truth.cell_count(), 0);
  std::vector<CellIndex> stack{start};
  reach[truth.index(start)] = 1;
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    const CellIndex next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const CellIndex& n : next) {
      if (truth.is_free(n) && !reach[truth.index(n)]) {
        reach[truth.index(n)] = 1;
        stack.push_back(n);
      }
    }
  }
  MapQuality q;
  for (std::size_t i = 0; i < truth.cell_count(); ++i) {
    const CellIndex tc = truth.cell_of_index(i);
    const CellIndex mc = map.cell_at(truth.cell_center(tc));
    const bool known = map.in_bounds(mc) && !map.is_unknown(mc);
    const bool map_free = known && map.is_free(mc);
    const bool truth_free = truth.is_free(tc);
    if (reach[i]) {
      ++q.reachable_free_cells;
      if (map_free) ++q.mapped_free_cells;
    }
    if (known) {
      ++q.known_cells;
      if (map_free != truth_free) ++q.wrong_cells;
    }
  }
  if (q.reachable_free_cells > 0) {
    q.mapped_fraction = static_cast<double>(q.mapped_free_cells) / q.reachable_free_cells;
  }
  if (q.known_cells > 0) q.wrong_fraction = static_cast<double>(q.wrong_cells) / q.known_cells;
  return q;
}

}  // namespace centibots::mapping
