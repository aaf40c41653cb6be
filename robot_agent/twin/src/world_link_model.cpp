#include "centibots/twin/world_link_model.hpp"

namespace centibots::twin {

WorldLinkModel::WorldLinkModel(const world::WallMap& walls, const world::RadioConfig& radio)
    : rule_(walls, radio) {}

bool WorldLinkModel::hears(const dispatch::Point2& a, const dispatch::Point2& b) const {
  std::lock_guard lock(mutex_);
  return rule_.in_reach({a.x_m, a.y_m}, {b.x_m, b.y_m});
}

}  // namespace centibots::twin
