cmake_minimum_required(VERSION 3.22)
project(centibots VERSION 0.1.0 LANGUAGES CXX)

# Centibots over DDS. See README.md for what it is; ../shared/DESIGN.md for the architecture.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CentibotsOptions)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

# DDS-free foundations first, then the DDS layer, then the components.
add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(services)
add_subdirectory(spare)
add_subdirectory(sim_world)
add_subdirectory(map_publisher)
add_subdirectory(dispatcher)
add_subdirectory(robot_agent)

# The processes: thin DDS adapters around the component libraries, one skeleton for all.
add_subdirectory(robot_agent/process)
add_subdirectory(dispatcher/process_dispatcher)
add_subdirectory(dispatcher/process_commander)
add_subdirectory(map_publisher/process)
add_subdirectory(spare/process)
add_subdirectory(sim_world/process)

if(CENTIBOTS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(CENTIBOTS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
