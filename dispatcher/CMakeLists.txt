# dispatcher: library centibots::dispatcher and its executable.
