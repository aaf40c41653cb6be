#pragma once
// The dispatcher's radio model (dispatch/link_model.hpp): sim_world's link rule on the known
// map, the range cut by the walls between two places (world/connectivity.hpp). The twin and
// the dispatcher process share it; in a deployment it would be the site survey's model.
#include <mutex>

#include "centibots/dispatch/link_model.hpp"
#include "centibots/world/connectivity.hpp"

namespace centibots::twin {

class WorldLinkModel final : public dispatch::LinkModel {
 public:
  /// `walls` must outlive the model.
  WorldLinkModel(const world::WallMap& walls, const world::RadioConfig& radio);
  [[nodiscard]] bool hears(const dispatch::Point2& a, const dispatch::Point2& b) const override;

 private:
  mutable std::mutex mutex_;  ///< the rule's cell-pair table fills lazily
  mutable world::Connectivity rule_;
};

}  // namespace centibots::twin
