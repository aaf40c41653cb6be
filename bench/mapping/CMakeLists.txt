# mapping_bench: the scripts/bench/mapping benchmark (issue 6) — in-process exploration runs.
centibots_add_executable(mapping_bench SOURCES mapping_bench.cpp DEPS centibots::mapping_sim CLI11::CLI11)
