#include "centibots/twin/map_fetch.hpp"

#include <optional>

#include "centibots/common/radio_addresses.hpp"

namespace centibots::twin {

Expected<std::pair<OccupancyGrid, MapOffer>, std::string> fetch_map(
    radio::Radio& wired, const std::function<void()>& pump, const std::atomic<bool>& stop, double retry_s) {
  std::optional<MapOffer> offer;
  wired.on<MapOffer>([&offer](const radio::Envelope&, const MapOffer& m) {
    if (!offer || m.version > offer->version) offer = m;
  });
  WallClock wall;
  while (!stop.load()) {
    wired.send(radio::kMapPublisherAddress, MapRequest{0});
    const double until = wall.now_s() + retry_s;
    while (!offer && !stop.load() && wall.now_s() < until) {
      wall.sleep_for(0.05, stop);
      pump();
    }
    if (offer) break;
  }
  if (!offer) return unexpected(std::string("stopped before map_publisher offered a map"));
  auto grid = decode_map(*offer);
  if (!grid) return unexpected(grid.error());
  return std::make_pair(std::move(*grid), *offer);
}

}  // namespace centibots::twin

namespace centibots::twin {

Expected<MissionMap, std::string> fetch_mission_map(radio::Radio& wired, const std::function<void()>& pump,
                                                    const std::atomic<bool>& stop, const MissionConfig& mission,
                                                    const spare::SpareConfig& spare_config) {
  auto map = fetch_map(wired, pump, stop);
  if (!map) return unexpected("map: " + map.error());
  MissionMap m;
  m.version = map->second.version;
  m.grid = std::move(map->first);
  const auto cc = mission_command_center(mission, m.grid);
  if (!cc) return unexpected(cc.error());
  m.command_center_m = *cc;
  auto tg = spare::Planner::create(m.grid, spare_config, Eigen::Vector2d(cc->x_m, cc->y_m));
  if (!tg) return unexpected("map v" + std::to_string(m.version) + ": no topological graph (" + tg.error().message + ")");
  m.tg = std::make_unique<spare::Planner>(std::move(*tg));
  return m;
}

}  // namespace centibots::twin
