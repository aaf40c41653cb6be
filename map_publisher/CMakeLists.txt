# map_publisher: library centibots::map_publisher and its executable.
