centibots_add_executable(commander SOURCES main.cpp DEPS centibots::services centibots::twin)
