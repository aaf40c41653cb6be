# dispatcher: library centibots::dispatch (DDS-free dispatcher, commander-side splitter,
# robot-side dispatcher chooser, protect-stage guard roster, mission lower bound).
# The DDS executables (dispatcher, commander) live in app/ and are added below by the lead.
centibots_add_library(dispatch
  SOURCES
    src/auction.cpp
    src/completion_csv.cpp
    src/dispatcher.cpp
    src/dispatcher_chooser.cpp
    src/dispatcher_config.cpp
    src/dispatcher_timed.cpp
    src/guard_roster.cpp
    src/hierarchy.cpp
    src/job.cpp
    src/job_book.cpp
    src/link_posts.cpp
    src/lower_bound.cpp
    src/messages.cpp
    src/partition.cpp
    src/partition_plan.cpp
    src/partition_routes.cpp
    src/post_assignment.cpp
    src/robot_registry.cpp
    src/strategy.cpp
  DEPS centibots::common yaml-cpp)
