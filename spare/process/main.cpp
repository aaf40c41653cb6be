// spare: task inference as a service (paper section 3). It takes the map from map_publisher
// over the wired network, builds the topological graph once per map version, and answers
// the commander's placement requests (search, protect, or any weight set the `spare` config
// section names) with the placed TG vertices, OOI and backbone first for protect.
#include <chrono>
#include <map>
#include <tuple>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/base_radios.hpp"
#include "centibots/services/base_service.hpp"
#include "centibots/spare/planner.hpp"
#include "centibots/spare/spare_config.hpp"
#include "centibots/twin/map_fetch.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/twin/spare_placements.hpp"

namespace {

using namespace centibots;

/// Identical requests (the commander retries until it hears back) get the same answer.
using RequestKey = std::tuple<std::string, int, bool, double, double>;
RequestKey key_of(const twin::PlacementRequest& r) {
  return {r.mission, r.robots, r.ooi_m.has_value(), r.ooi_m ? r.ooi_m->x_m : 0.0, r.ooi_m ? r.ooi_m->y_m : 0.0};
}

}  // namespace

int main(int argc, char** argv) {
  twin::MissionConfig mission;
  spare::SpareConfig spare_config;
  BaseServiceSpec spec;
  spec.kind = "spare";
  spec.description = "Task inference: grid to topological graph to placements.";
  spec.read_config = [&](const YAML::Node& root, ConfigErrors& errors) {
    mission = twin::read_mission_config(root, errors);
    ConfigReader r(root["spare"], "spare", errors);
    spare::read_config(r, spare_config);
    spare::validate(spare_config, "spare", errors);
  };
  spec.run = [&](ProcessContext& ctx, int, ServiceRegistry&) {
    BaseRadios radios(ctx, radio::kSpareAddress, /*with_radio=*/false);
    const auto t0 = std::chrono::steady_clock::now();
    auto map = twin::fetch_mission_map(radios.wired(), [&] { radios.pump(); }, ctx.stop_flag(), mission, spare_config);
    if (!map) {
      if (ctx.stop_requested()) return 0;
      ctx.log().error("{}", map.error());
      return 1;
    }
    const auto* cc = &map->command_center_m;
    const auto& planner = map->tg;
    ctx.log().info("map v{}: TG of {} vertices ({:.0f} ms from the first map request)", map->version,
                   planner->graph().vertices().size(),
                   std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    twin::SparePlacements placements(*planner, {cc->x_m, cc->y_m}, ctx.master_seed());
    std::map<RequestKey, twin::PlacementReply> answered;
    radios.wired().on<twin::PlacementRequest>([&](const radio::Envelope& e, const twin::PlacementRequest& r) {
      const auto key = key_of(r);
      auto it = answered.find(key);
      if (it == answered.end()) {
        twin::PlacementReply reply;
        reply.mission = r.mission;
        if (spare_config.missions.count(r.mission) == 0) {
          reply.error = "unknown mission '" + r.mission + "' (not in spare.missions)";
        } else if (r.robots < 1) {
          reply.error = "robots must be >= 1";
        } else {
          const auto s = std::chrono::steady_clock::now();
          auto placed = placements.place(r.mission, r.robots, r.ooi_m);
          if (placed) reply.placements = std::move(*placed);
          else reply.error = placed.error();
          ctx.log().info("{} placement for {} robots: {} vertices in {:.1f} ms{}", r.mission, r.robots,
                         reply.placements.size(),
                         std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s).count(),
                         reply.error.empty() ? "" : " (" + reply.error + ")");
        }
        it = answered.emplace(key, std::move(reply)).first;
      }
      auto reply = it->second;
      reply.request = r.request;
      radios.wired().send(e.source, reply);
    });
    WallClock wall;
    while (!ctx.stop_requested()) {
      wall.sleep_for(0.05, ctx.stop_flag());
      radios.pump();
    }
    return 0;
  };
  return run_base_service(argc, argv, spec);
}
