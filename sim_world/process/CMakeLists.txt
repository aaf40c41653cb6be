centibots_add_executable(sim_world
  SOURCES main.cpp sim_world_config.cpp body_server.cpp radio_relay.cpp sim_loop.cpp
  DEPS centibots::services centibots::world)
target_compile_definitions(sim_world PRIVATE CENTIBOTS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
