# world_bench: real-time factor of the in-process world (scripts/bench/world runs it).
centibots_add_executable(world_bench SOURCES world_bench.cpp DEPS centibots::world CLI11::CLI11)
target_compile_definitions(world_bench PRIVATE CENTIBOTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
