# The in-process twin: world + brains + dispatchers + commander on one thread.
centibots_add_library(twin
  SOURCES
    src/commander.cpp
    src/dispatch_events.cpp
    src/map_fetch.cpp
    src/mission_config.cpp
    src/failure_spec.cpp
    src/mission_record.cpp
    src/tg_travel_cost.cpp
    src/world_link_model.cpp
    src/twin.cpp
    src/world_radio.cpp
    src/wired_messages.cpp
  DEPS centibots::robot centibots::world centibots::spare centibots::dispatch ZLIB::ZLIB)
target_compile_definitions(centibots_twin PRIVATE CENTIBOTS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# Target name differs from the library (centibots_twin); the binary is bin/centibots_twin.
centibots_add_executable(centibots_twin_app SOURCES app/main.cpp DEPS centibots::twin CLI11::CLI11)
set_target_properties(centibots_twin_app PROPERTIES OUTPUT_NAME centibots_twin)
