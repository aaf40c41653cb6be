# robot_agent: library centibots::robot (DDS-free brain: devices, A*, acts, behaviour loop,
# radio messages) and the in-process twin (twin/). The process (process/) is the lead's.
centibots_add_library(robot
  SOURCES
    src/acts.cpp
    src/brain.cpp
    src/make_way.cpp
    src/messages.cpp
    src/path_planner.cpp
    src/sweep_view.cpp
  DEPS centibots::common centibots::dispatch nlohmann_json::nlohmann_json Eigen3::Eigen)
add_subdirectory(twin)
