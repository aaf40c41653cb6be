centibots_add_executable(sim_world SOURCES main.cpp DEPS centibots::services)
