# The full mission from an unknown building (issue 6): mapper robots (scripts/launch
# --mappers N: robots 0..N-1) explore the shipped office and send their scans to
# map_publisher, which fuses them; when every mapper is done the commander has spare place
# the search on the fused map, then search and protect as in default.yaml. The building's
# extent comes from mission.map (the office's outline), none of its cells.
clock: sim
mission:
  mapping: true
  dispatchers: 1
  wait_for_robots: 100
  start_timeout_s: 60.0
  protect: true
  protect_after_search: true
  guard_fraction: 0.8
  protect_hold_s: 20.0
  max_sim_s: 7200.0
  connectivity_wait_s: 120.0   # paper 4.2: an idle robot that hears nothing waits 2 min, then heads back
  report_carry_after_s: 15.0   # ours: with completions nobody confirmed, head back after 15 s (0: off)
  link_regain_after_s: 13.0    # ours: idle and unheard 13 s, drive back into reach and stay there as a link (0: off)
  link_post_hold_s: 40.0       # ours: tour done, wait this long on the link post the dispatcher planned before heading back
  make_way_clearance_m: 0.9    # ours: idle robots this close to a jammed robot's way move off it (0: off)
map_publisher:
  mode: fuse
  # state_dir: where the fusion state and map.yaml go; required unless mission.record_dir is
  # set (then <record_dir>/map_publisher). Per run: a restarted map_publisher resumes from it.
  # scripts/launch --config config/missions/mapping.yaml --set mission.record_dir=runs/x/record
  persist_period_s: 5.0
  publish_period_s: 5.0
  save_map_period_s: 30.0
  min_mappers: 1
  max_mapping_s: 1800.0
  # Mapping also ends this long after the last mapper said it is done, even if a mapper
  # wedged out of radio range still holds scans (two 100-robot runs of 2026-12-17: every
  # mapper done by 1069 s and by 1210 s, mapping cut by max_mapping_s at 1805 s both times).
  done_grace_s: 60.0
mapper:
  done_after_s: 20.0
  # Out of the base's radio range a mapper keeps its scans until it comes back; with 94
  # explorers waiting in the start room nobody relays them, and map_publisher's
  # max_mapping_s then cut mapping with what had reached it (0.54 of the office at 1800 s
  # in a 100-robot run, 2026-12-17). After this budget each mapper drives home and hands
  # every scan over before the cut. In-process (no budget), 6 mappers map the office in ~700 s.
  time_budget_s: 1200.0
  battery_reserve: 0.2
  return_home: true
  # when the map is final each mapper becomes an explorer and searches with the others
  explore_after: true
  # scans shared among the mappers and map_publisher by digest exchange (scan_sync.hpp)
  sync_period_s: 2.0
  sync_max_scans: 120
  # own scans in flight to map_publisher at once: a mapper back in range after a long
  # absence uploads its backlog at ~60 scans per sim second instead of ~16
  uplink_window: 32
dispatcher:
  mode: managed
  strategy: partition
  requeue_after_s: 30.0
  partition:
    # ours: relay chains toward the tours that end farthest out, each post the farthest site
    # on the way that hears the last by the building's radio (by_radio; off: a post every
    # spacing_m of travel); each post ends a tour (first the one ending nearest, within 25 m;
    # then the tours are balanced with the walks to their posts); its robot stands there once
    # done (spacing_m 0: no posts)
    links: {spacing_m: 15.0, max_walk_m: 25.0, by_radio: true}
  protect:
    replace_below_battery: 0.25
    guard_silent_after_s: 60.0
    out_of_reach_recheck_s: 600.0   # a guard known alive only from carried news (post beyond reach)
chooser:
  answer_timeout_s: 3.0
  retry_unreachable_after_s: 20.0
  retry_empty_after_s: 10.0
sim_world:
  real_time_factor: 1.0
  robot_types:
    # The mappers search after mapping (explore_after): their Pioneers carry a camera too.
    pioneer2:
      camera:
        enabled: true
