# centibots::common — DDS-free foundations every component shares: the occupancy grid and
# map files, typed configuration, reproducible randomness, Expected.
centibots_add_library(common
  SOURCES
    src/config.cpp
  DEPS Eigen3::Eigen yaml-cpp opencv_core opencv_imgcodecs opencv_imgproc)
