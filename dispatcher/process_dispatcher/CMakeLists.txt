centibots_add_executable(dispatcher SOURCES main.cpp DEPS centibots::services centibots::twin)
