# Scenario tests: real processes with a bounded duration and a checked end condition.
centibots_add_test(test_scenario_sim_world_radio SOURCES test_sim_world_radio.cpp
  DEPS centibots::services centibots::common LABELS process TIMEOUT 300)
target_include_directories(test_scenario_sim_world_radio PRIVATE ${PROJECT_SOURCE_DIR}/test/services)
add_dependencies(test_scenario_sim_world_radio sim_world robot_agent)
centibots_add_test(test_scenario_sim_clock_control SOURCES test_sim_clock_control.cpp
  DEPS centibots::services centibots::common LABELS process TIMEOUT 300)
target_include_directories(test_scenario_sim_clock_control PRIVATE ${PROJECT_SOURCE_DIR}/test/services)
add_dependencies(test_scenario_sim_clock_control sim_world centibots_sim_control)
centibots_add_test(test_scenario_mission SOURCES test_mission_processes.cpp
  DEPS centibots::services nlohmann_json::nlohmann_json LABELS process TIMEOUT 1200)
target_include_directories(test_scenario_mission PRIVATE ${PROJECT_SOURCE_DIR}/test/services)
add_dependencies(test_scenario_mission sim_world robot_agent dispatcher commander spare map_publisher)
centibots_add_test(test_scenario_inject SOURCES test_inject_processes.cpp
  DEPS centibots::services LABELS process TIMEOUT 300)
target_include_directories(test_scenario_inject PRIVATE ${PROJECT_SOURCE_DIR}/test/services)
add_dependencies(test_scenario_inject sim_world robot_agent dispatcher commander spare map_publisher centibots_inject)
centibots_add_test(test_scenario_mapping SOURCES test_mapping_processes.cpp
  DEPS centibots::services centibots::mapping centibots::world centibots::idl LABELS process TIMEOUT 300)
target_include_directories(test_scenario_mapping PRIVATE ${PROJECT_SOURCE_DIR}/test/services)
add_dependencies(test_scenario_mapping sim_world robot_agent dispatcher commander spare map_publisher)
centibots_add_test(test_scenario_commander_record SOURCES test_commander_record_processes.cpp
  DEPS centibots::services centibots::twin LABELS process TIMEOUT 900)
target_include_directories(test_scenario_commander_record PRIVATE ${PROJECT_SOURCE_DIR}/test/services)
add_dependencies(test_scenario_commander_record sim_world robot_agent dispatcher commander spare map_publisher)
