# robot_agent: library centibots::robot_agent and its executable.
