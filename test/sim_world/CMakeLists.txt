# Tests of the world-model library (centibots::world): no DDS, no processes.
foreach(suite kinematics follower collision battery raycast laser_robots radio determinism sensors config)
  centibots_add_test(test_world_${suite} SOURCES test_${suite}.cpp DEPS centibots::world
    LABELS sim_world TIMEOUT 60)
endforeach()
