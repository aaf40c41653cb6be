centibots_add_executable(robot_agent SOURCES main.cpp DEPS centibots::services)
