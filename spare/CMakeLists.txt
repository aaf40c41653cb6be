# spare: library centibots::spare and its executable.
