centibots_add_test(test_common_config SOURCES test_config.cpp DEPS centibots::common)
# The fixtures are written with OpenCV, read back with our own PGM/PNG reader.
centibots_add_test(test_common_map_io SOURCES test_map_io.cpp DEPS centibots::common opencv_imgcodecs)
centibots_add_test(test_common_distance_transform SOURCES test_distance_transform.cpp DEPS centibots::common)
centibots_add_test(test_common_newest_per_key_writer SOURCES test_newest_per_key_writer.cpp DEPS centibots::common)
centibots_add_test(test_common_wall_distance SOURCES test_wall_distance.cpp DEPS centibots::common)
