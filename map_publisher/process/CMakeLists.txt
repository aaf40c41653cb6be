centibots_add_executable(map_publisher
  SOURCES main.cpp map_publisher_config.cpp fuse_mode.cpp grid_topic.cpp
  DEPS centibots::services centibots::twin centibots::mapping)
