# Scenario tests: real processes with a bounded duration and a checked end condition.
centibots_add_test(test_scenario_sim_world_radio SOURCES test_sim_world_radio.cpp
  DEPS centibots::services centibots::common LABELS process TIMEOUT 300)
target_include_directories(test_scenario_sim_world_radio PRIVATE ${PROJECT_SOURCE_DIR}/test/services)
add_dependencies(test_scenario_sim_world_radio sim_world robot_agent)
