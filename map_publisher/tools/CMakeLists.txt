# centibots_map_explore: an in-process mapping run (World + mappers + fusion), writing the
# map as map_server files and a PNG sequence of the map growing.
centibots_add_executable(centibots_map_explore
  SOURCES map_explore_main.cpp
  DEPS centibots::mapping_sim CLI11::CLI11 opencv_core opencv_imgcodecs)

# centibots_map_quality: a saved map against the ground truth (mapped and wrong fractions).
centibots_add_executable(centibots_map_quality
  SOURCES map_quality_main.cpp
  DEPS centibots::mapping_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
