# SPARE benchmark program, run by scripts/bench/spare.
centibots_add_executable(bench_spare SOURCES bench_spare.cpp DEPS centibots::spare nlohmann_json::nlohmann_json)
