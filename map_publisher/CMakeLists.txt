# map_publisher: the DDS-free mapping libraries (issue 6). The process (process/) is added by
# the top-level CMakeLists; tools/ holds the in-process exploration tool.
# centibots::mapping — log-odds fusion, persistence, frontiers, coordinated assignment, the
# sans-IO mapper behaviour, store-and-forward, map quality. No world, no DDS.
centibots_add_library(mapping
  SOURCES
    src/assignment.cpp
    src/frontier.cpp
    src/fusion_core.cpp
    src/home_trail.cpp
    src/log_odds_map.cpp
    src/map_quality.cpp
    src/map_state.cpp
    src/mapper.cpp
    src/planner.cpp
    src/scan_forwarder.cpp
    src/scan_sync.cpp
    src/scan_uplink.cpp
    src/teammate_mask.cpp
  DEPS centibots::common Eigen3::Eigen nlohmann_json::nlohmann_json)

# centibots::mapping_sim — the in-process exploration run against the world model.
centibots_add_library(mapping_sim
  SOURCES src/exploration.cpp
  DEPS centibots::mapping centibots::world)

add_subdirectory(tools)
