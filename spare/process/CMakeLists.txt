centibots_add_executable(spare SOURCES main.cpp DEPS centibots::services centibots::twin)
