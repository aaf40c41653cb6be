centibots_add_executable(map_publisher SOURCES main.cpp DEPS centibots::services centibots::twin)
