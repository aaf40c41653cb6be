# sim_world: the DDS-free world-model library centibots::world (this file) and the sim_world
# process (app/, appended below by its owner).
centibots_add_library(world
  SOURCES
    src/command_center.cpp
    src/connectivity.cpp
    src/kinematics.cpp
    src/radio_medium.cpp
    src/robot_type.cpp
    src/sensors.cpp
    src/wall_map.cpp
    src/world.cpp
    src/world_config.cpp
    src/world_motion.cpp
    src/world_placement.cpp
  DEPS centibots::common Eigen3::Eigen yaml-cpp)
