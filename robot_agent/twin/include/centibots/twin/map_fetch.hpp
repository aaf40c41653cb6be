#pragma once
// A base service's first step: ask map_publisher for the map over the wired network until
// an offer arrives (map_publisher may start later, or restart). DDS-free.
#include <atomic>
#include <functional>
#include <string>

#include "centibots/common/clock.hpp"
#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/common/radio.hpp"
#include "centibots/twin/wired_messages.hpp"

namespace centibots::twin {

/// `pump` runs the wired handlers (BaseRadios::pump); asks every `retry_s` wall seconds.
/// Returns the grid and the offer's version, or an error (stopped, or a bad offer).
Expected<std::pair<OccupancyGrid, MapOffer>, std::string> fetch_map(
    radio::Radio& wired, const std::function<void()>& pump, const std::atomic<bool>& stop,
    double retry_s = 1.0);

}  // namespace centibots::twin

#include <memory>

#include "centibots/spare/planner.hpp"
#include "centibots/twin/mission_config.hpp"

namespace centibots::twin {

/// What a base service knows of the building once map_publisher answered: the grid, the
/// command center, and the TG its travel costs (or placements) use.
struct MissionMap {
  OccupancyGrid grid;
  std::uint32_t version = 0;
  dispatch::Point2 command_center_m;
  std::unique_ptr<spare::Planner> tg;
};

/// fetch_map, then the command center and the TG; the error says which step failed.
Expected<MissionMap, std::string> fetch_mission_map(radio::Radio& wired, const std::function<void()>& pump,
                                                    const std::atomic<bool>& stop, const MissionConfig& mission,
                                                    const spare::SpareConfig& spare_config = {});

}  // namespace centibots::twin
