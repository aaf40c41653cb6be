# centibots::services — the DDS layer: participant factory, service registry, radio
# transports, clock, and the process skeleton every executable runs.
centibots_add_library(services
  SOURCES
    src/dds_config.cpp
    src/participant.cpp
    src/key_filter.cpp
    src/registry_table.cpp
    src/registry.cpp
    src/dds_clock.cpp
    src/radio_frame_convert.cpp
    src/sim_radio.cpp
    src/body_link.cpp
    src/process.cpp
    src/base_service.cpp
  DEPS centibots::common centibots::idl spdlog::spdlog CLI11::CLI11 Threads::Threads)
target_compile_definitions(centibots_services PRIVATE CENTIBOTS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# Command-line tools: list live services, watch joins and leaves, control the sim clock.
centibots_add_executable(centibots_list SOURCES tools/list.cpp DEPS centibots::services)
centibots_add_executable(centibots_watch SOURCES tools/watch.cpp DEPS centibots::services)
# Pause, resume or re-pace sim_world's clock.
centibots_add_executable(centibots_sim_control SOURCES tools/sim_control.cpp DEPS centibots::services)
# Record sim_world's ground truth to CSV (where is everyone; the run's animation).
centibots_add_executable(centibots_truth SOURCES tools/truth.cpp DEPS centibots::services)
# Failure injection for multi-process runs: mission.failures at their sim times (issue 7).
centibots_add_executable(centibots_inject SOURCES tools/inject.cpp DEPS centibots::services centibots::twin)
