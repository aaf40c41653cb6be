centibots_add_executable(robot_agent SOURCES main.cpp robot_agent_config.cpp DEPS centibots::services)
