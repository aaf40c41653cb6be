# centibots::common — DDS-free foundations every component shares: the occupancy grid and
# map files, typed configuration, reproducible randomness, Expected.
centibots_add_library(common
  SOURCES
    src/config.cpp
    src/clock.cpp
    src/radio.cpp
    src/distance_transform.cpp
    src/inflation.cpp
    src/wall_distance.cpp
    src/map_io.cpp
    src/image_io.cpp
    src/office_generator.cpp
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads PNG::PNG)
