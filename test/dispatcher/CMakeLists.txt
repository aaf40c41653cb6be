# Tests of centibots::dispatch (DDS-free dispatcher logic, issue 5).
centibots_add_test(test_dispatch_strategy SOURCES test_strategy.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_partition SOURCES test_partition.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_auction SOURCES test_auction.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_dispatcher SOURCES test_dispatcher.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_hierarchy SOURCES test_hierarchy.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_protect SOURCES test_protect.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_post_assignment SOURCES test_post_assignment.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_config SOURCES test_config.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_mission SOURCES test_mission.cpp DEPS centibots::dispatch
                   LABELS dispatch)
centibots_add_test(test_dispatch_link_posts SOURCES test_link_posts.cpp DEPS centibots::dispatch
                   LABELS dispatch)
