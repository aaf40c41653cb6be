# sim_world: library centibots::sim_world and its executable.
