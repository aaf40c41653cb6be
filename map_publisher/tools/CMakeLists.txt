# centibots_map_explore: an in-process mapping run (World + mappers + fusion), writing the
# map as map_server files and a PNG sequence of the map growing.
centibots_add_executable(centibots_map_explore
  SOURCES map_explore_main.cpp
  DEPS centibots::mapping_sim CLI11::CLI11 opencv_core opencv_imgcodecs)
