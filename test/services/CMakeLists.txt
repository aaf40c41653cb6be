centibots_add_test(test_services_registry_table SOURCES test_registry_table.cpp DEPS centibots::services)
centibots_add_test(test_services_config SOURCES test_services_config.cpp DEPS centibots::services)
centibots_add_test(test_common_clock SOURCES test_clock.cpp DEPS centibots::common)
centibots_add_test(test_common_radio SOURCES test_radio.cpp DEPS centibots::common)
centibots_add_test(test_services_direct_radio SOURCES test_direct_radio.cpp DEPS centibots::services LABELS dds TIMEOUT 120)
centibots_add_test(test_services_receiver_topics SOURCES test_receiver_topics.cpp DEPS centibots::services LABELS dds TIMEOUT 120)
centibots_add_test(test_services_registry_dds SOURCES test_registry_dds.cpp DEPS centibots::services LABELS dds TIMEOUT 120)
centibots_add_test(test_services_cli SOURCES test_cli.cpp DEPS centibots::services LABELS process TIMEOUT 120)
# Launches 20 real processes behind a Discovery Server with scripts/launch, kills 3.
centibots_add_test(test_services_launch_integration SOURCES test_launch_integration.cpp
  DEPS centibots::services nlohmann_json::nlohmann_json LABELS process TIMEOUT 240)
add_dependencies(test_services_cli robot_agent dispatcher commander map_publisher spare sim_world centibots_list)
add_dependencies(test_services_launch_integration robot_agent dispatcher commander map_publisher spare sim_world
  centibots_list centibots_watch)
