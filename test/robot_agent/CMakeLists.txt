centibots_add_test(robot_agent_unit_tests
  SOURCES test_path_planner.cpp test_acts.cpp test_brain.cpp
  DEPS centibots::robot LABELS robot_agent TIMEOUT 60)
centibots_add_test(robot_agent_twin_tests
  SOURCES test_twin.cpp
  DEPS centibots::twin LABELS robot_agent TIMEOUT 180)
centibots_add_test(robot_agent_failure_spec_tests
  SOURCES test_failure_spec.cpp
  DEPS centibots::twin LABELS robot_agent TIMEOUT 60)
centibots_add_test(robot_agent_twin_record_tests
  SOURCES test_twin_record.cpp
  DEPS centibots::twin LABELS robot_agent TIMEOUT 180)
add_dependencies(robot_agent_twin_record_tests centibots_twin_app)
centibots_add_test(robot_agent_dispatch_events_tests
  SOURCES test_dispatch_events.cpp
  DEPS centibots::twin LABELS robot_agent TIMEOUT 60)
centibots_add_test(robot_agent_world_radio_tests
  SOURCES test_world_radio.cpp
  DEPS centibots::twin LABELS robot_agent TIMEOUT 60)
centibots_add_test(robot_agent_wired_messages_tests
  SOURCES test_wired_messages.cpp
  DEPS centibots::twin LABELS robot_agent TIMEOUT 60)
