centibots_add_test(test_common_config SOURCES test_config.cpp DEPS centibots::common)
