centibots_add_executable(robot_agent
  SOURCES main.cpp robot_agent_config.cpp linked_body.cpp brain_runner.cpp mapper_runner.cpp grid_follower.cpp
  DEPS centibots::services centibots::robot centibots::twin centibots::mapping)
