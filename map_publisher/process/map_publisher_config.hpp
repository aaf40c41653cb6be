#pragma once
// The `map_publisher` config section: a known map offered as it is (the search-only
// mission), or the mappers' scans fused into a growing map (issue 6).
#include <optional>
#include <string>

#include "centibots/common/config.hpp"
#include "centibots/twin/mission_config.hpp"

namespace centibots {

enum class MapPublisherMode { kKnown, kFuse };

struct MapPublisherConfig {
  MapPublisherMode mode = MapPublisherMode::kKnown;
  /// fuse: where the fusion state and the saved maps go; unset: <mission.record_dir>/map_publisher
  std::optional<std::string> state_dir;
  /// fuse: the fusion state is persisted this often while it changes (sim seconds), and at
  /// the end of mapping and at stop
  double persist_period_s = 5.0;
  /// fuse: the OccupancyGrid topic is written this often while the map changes (sim seconds)
  double publish_period_s = 5.0;
  /// fuse: map_server YAML + PGM (state_dir/map.yaml) this often while it changes (sim s)
  double save_map_period_s = 30.0;
  /// fuse: mapping ends when this many mappers are done with all their scans in, and every
  /// mapper in the registry is
  int min_mappers = 1;
  /// fuse: mapping ends this long (sim seconds) after the first scan whatever the mappers
  /// say; null: no limit
  std::optional<double> max_mapping_s = 1800.0;
  /// fuse: mapping also ends this long (sim seconds) after the last mapper in the registry
  /// said it is done, scans still on the way or not (mapping::FusionEndParams); null: never
  std::optional<double> done_grace_s = 60.0;
  /// fuse: frontier claims of one mapper are relayed to the others, and a mapper's scan
  /// digest is answered with the others' scans it lacks (mapping/scan_sync.hpp)
  bool relay = true;
  /// progress line period, wall seconds
  double progress_period_s = 10.0;
  /// fuse: the ground under every robot it hears of is free for good (LogOddsMap::
  /// mark_stood_on), out to the robot's radius plus half a cell: explorers from their status
  /// reports, mappers from their scans' poses. The defaults are the bodies' radii
  /// (config/robots/amigobot.yaml, pioneer2.yaml); 0 turns it off.
  double explorer_radius_m = 0.14;
  double mapper_radius_m = 0.25;
};

/// Reads and validates the section (every error with its key path). `mission` gives the
/// default state_dir.
MapPublisherConfig read_map_publisher_config(const YAML::Node& root, const twin::MissionConfig& mission,
                                             ConfigErrors& errors);

}  // namespace centibots
