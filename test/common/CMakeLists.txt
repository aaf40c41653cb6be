centibots_add_test(test_common_config SOURCES test_config.cpp DEPS centibots::common)
centibots_add_test(test_common_map_io SOURCES test_map_io.cpp DEPS centibots::common)
