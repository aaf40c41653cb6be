# Tests of centibots::mapping (issue 6): fusion, persistence, frontiers, assignment, mapper,
# store-and-forward, quality.
centibots_add_test(mapping_tests
  SOURCES
    fusion_test.cpp
    persistence_test.cpp
    frontier_test.cpp
    assignment_test.cpp
    forwarder_test.cpp
    exploration_test.cpp
    uplink_test.cpp
    fusion_core_test.cpp
    scan_sync_test.cpp
    planning_view_test.cpp
    give_up_test.cpp
    teamwork_test.cpp
    convoy_test.cpp
    teammate_poses_test.cpp
    squeeze_test.cpp
    home_trail_test.cpp
  DEPS centibots::mapping centibots::mapping_sim
  LABELS mapping
  TIMEOUT 120)
