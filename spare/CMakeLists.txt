# spare: library centibots::spare (task inference, DDS-free) and its command-line tools.
# spare/app/spare_service.cpp (the DDS process) is added by its owner.
centibots_add_library(spare
  SOURCES
    src/skeleton.cpp
    src/tg_builder.cpp
    src/tg_trace.cpp
    src/tg_simplify.cpp
    src/tg_finalize.cpp
    src/tg_complete.cpp
    src/topo_graph.cpp
    src/costs.cpp
    src/costs_move.cpp
    src/draw.cpp
    src/annealer.cpp
    src/baselines.cpp
    src/spare_config.cpp
    src/planner.cpp
    src/coverage.cpp
    src/visibility.cpp
    src/export.cpp
  DEPS centibots::common Boost::boost opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
centibots_add_executable(spare_tool SOURCES app/spare_tool.cpp
  DEPS centibots::spare CLI11::CLI11)
centibots_add_executable(generate_office SOURCES app/generate_office.cpp
  DEPS centibots::common CLI11::CLI11)
