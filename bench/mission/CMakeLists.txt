# path_clearance: how close the robot planner's planned lines pass to the walls (issue 5's
# mission bench diagnostics: a line that clips a door frame makes the robot bump and stall).
centibots_add_executable(path_clearance SOURCES path_clearance.cpp DEPS centibots::robot centibots::world CLI11::CLI11)
target_compile_definitions(path_clearance PRIVATE CENTIBOTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
