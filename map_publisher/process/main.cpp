// map_publisher: the occupancy grid of the command center, offered to the other base
// services over the wired network (twin/wired_messages.hpp: MapRequest -> MapOffer).
//   map_publisher.mode: known — the known map of the mission (mission.map, or the shipped
//     office): the search-only mission, where the building is known.
//   map_publisher.mode: fuse — the mappers' scans fused into a growing map (fuse_mode.hpp,
//     issue 6); the map is offered once mapping is over.
// Both answer MappingStatusRequest, so the commander's mapping stage works with either.
#include "centibots/common/map_io.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/base_radios.hpp"
#include "centibots/services/base_service.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/twin/wired_messages.hpp"
#include "fuse_mode.hpp"
#include "map_publisher_config.hpp"

namespace {
using namespace centibots;

int run_known_mode(ProcessContext& ctx, const twin::MissionConfig& mission) {
  const std::string file = twin::mission_map_file(mission);
  auto grid = load_map_server(file);
  if (!grid) {
    ctx.log().error("{}: {}", file, grid.error().message);
    return 2;
  }
  auto offer = twin::encode_map(*grid, 1, /*final=*/true);
  if (!offer) {
    ctx.log().error("{}: {}", file, offer.error());
    return 2;
  }
  ctx.log().info("offering {} ({}x{} cells at {} m, {} bytes deflated)", file, grid->width(), grid->height(),
                 grid->resolution_m(), offer->cells_z.size());
  BaseRadios radios(ctx, radio::kMapPublisherAddress, /*with_radio=*/false);
  std::uint64_t served = 0;
  radios.wired().on<twin::MapRequest>([&](const radio::Envelope& e, const twin::MapRequest& r) {
    if (r.have_version >= offer->version) return;
    const auto sent = radios.wired().send(e.source, *offer);
    ++served;
    ctx.log().debug("map v{} to {}: {}", offer->version, e.source, radio::to_string(sent));
  });
  radios.wired().on<twin::MappingStatusRequest>([&](const radio::Envelope& e, const twin::MappingStatusRequest& r) {
    twin::MappingStatus s;
    s.request = r.request;
    s.final = true;
    s.version = offer->version;
    s.known_fraction = 1.0;
    s.end_reason = "known map";
    radios.wired().send(e.source, s);
  });
  WallClock wall;
  while (!ctx.stop_requested()) {
    wall.sleep_for(0.05, ctx.stop_flag());
    radios.pump();
  }
  ctx.log().info("served the map {} times", served);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  twin::MissionConfig mission;
  MapPublisherConfig config;
  BaseServiceSpec spec;
  spec.kind = "map_publisher";
  spec.description = "Fuses mapper scans into the occupancy grid and offers it to the base services.";
  spec.radio_location = RadioLocation::kCommandCenter;
  spec.radio_id = [](int) { return radio::kMapPublisherAddress; };
  spec.read_config = [&](const YAML::Node& root, ConfigErrors& errors) {
    mission = twin::read_mission_config(root, errors);
    config = read_map_publisher_config(root, mission, errors);
  };
  spec.run = [&](ProcessContext& ctx, int, ServiceRegistry& registry) {
    if (config.mode == MapPublisherMode::kFuse) return run_fuse_mode(ctx, registry, mission, config);
    return run_known_mode(ctx, mission);
  };
  return run_base_service(argc, argv, spec);
}
