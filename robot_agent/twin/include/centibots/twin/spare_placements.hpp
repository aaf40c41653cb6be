#pragma once
// PlacementSource on an in-process spare::Planner: the twin calls it directly, the spare
// service answers placement requests with it.
#include <Eigen/Core>
#include <algorithm>
#include <set>

#include "centibots/spare/planner.hpp"
#include "centibots/twin/commander.hpp"

namespace centibots::twin {

class SparePlacements final : public PlacementSource {
 public:
  SparePlacements(const spare::Planner& planner, Eigen::Vector2d cc_m, std::uint64_t seed)
      : planner_(planner), cc_m_(std::move(cc_m)), seed_(seed) {}
  Expected<std::vector<dispatch::Placement>, std::string> place(
      const std::string& mission, int robots, const std::optional<dispatch::Point2>& ooi_m) override {
    spare::PlaceRequest r;
    r.mission = mission;
    r.robots = robots;
    if (ooi_m) r.ooi_m = Eigen::Vector2d(ooi_m->x_m, ooi_m->y_m);
    r.command_center_m = cc_m_;
    r.seed = seed_;
    const auto p = planner_.place(r);
    if (!p) return unexpected(std::string("spare failed for mission ") + mission);
    // OOI vertex, then the backbone (OOI -> command center), then the rest: a capped
    // protect placement keeps the posts that matter most.
    std::vector<int> order;
    std::set<int> seen;
    const auto push = [&](int v) {
      if (seen.insert(v).second) order.push_back(v);
    };
    const std::set<int> placed(p->vertices.begin(), p->vertices.end());
    if (p->ooi_vertex && placed.count(*p->ooi_vertex) != 0) push(*p->ooi_vertex);
    for (int v : p->backbone)
      if (placed.count(v) != 0) push(v);
    for (int v : p->vertices) push(v);
    std::vector<dispatch::Placement> out;
    for (int v : order) {
      const auto& pos = planner_.graph().vertices()[static_cast<std::size_t>(v)].position_m;
      out.push_back({static_cast<dispatch::NodeId>(v), {pos.x(), pos.y()}});
    }
    return out;
  }

 private:
  const spare::Planner& planner_;
  Eigen::Vector2d cc_m_;
  std::uint64_t seed_;
};

}  // namespace centibots::twin
