#pragma once
// map_publisher in fuse mode (issue 6): the mappers' scans arrive over the base station's
// radio, are acknowledged (so the mappers' uplinks drop them) and fused into the log-odds
// map (FusionCore); scans and frontier claims are relayed to the other mappers (their
// coordination goes through the command center); the state is persisted so a restart loses
// nothing; the grid goes out on the OccupancyGrid topic and as map_server YAML + PGM; the
// base services' MapRequests are answered once mapping is over, with the final map.
#include "centibots/services/process.hpp"
#include "centibots/services/registry.hpp"
#include "centibots/twin/mission_config.hpp"
#include "map_publisher_config.hpp"

namespace centibots {

int run_fuse_mode(ProcessContext& ctx, ServiceRegistry& registry, const twin::MissionConfig& mission,
                  const MapPublisherConfig& config);

}  // namespace centibots
