find_package(GTest REQUIRED)
# Tests mirror the component folders; each folder's CMakeLists adds its suites.
foreach(dir common services spare sim_world map_publisher dispatcher robot_agent scenarios scripts)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
