# The default mission: the shipped office (config/buildings/office.yaml, ~2,200 m2), the
# robots started by scripts/launch, search then protect, one team dispatcher in managed
# mode with our partition strategy. Every process reads this one document and takes its
# own sections; `scripts/launch --config` passes it to all of them.
# Mission processes time everything by sim_world's clock (DESIGN.md, "Time").
clock: sim
mission:
  # map: config/buildings/office.yaml   # the known building (search without mapping)
  dispatchers: 1
  wait_for_robots: 100       # start the search when this many robots are registered ...
  start_timeout_s: 60.0      # ... or this long after the commander is up, with those there are
  protect: true
  protect_after_search: true
  guard_fraction: 0.8
  protect_hold_s: 20.0
  max_sim_s: 3600.0
  connectivity_wait_s: 120.0   # paper 4.2: an idle robot that hears nothing waits 2 min, then heads back
  report_carry_after_s: 15.0   # ours: with completions nobody confirmed, head back after 15 s (0: off)
  link_regain_after_s: 13.0    # ours: idle and unheard 13 s, drive back into reach and stay there as a link (0: off)
  link_post_hold_s: 40.0       # ours: tour done, wait this long on the link post the dispatcher planned before heading back
  make_way_clearance_m: 0.9    # ours: idle robots this close to a jammed robot's way move off it (0: off)
dispatcher:
  mode: managed              # managed | auction | auction_as_managed
  strategy: partition        # closest | farthest | clustering | partition (ours)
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
