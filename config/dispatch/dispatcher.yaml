# Example configuration of one team dispatcher and of the robots' dispatcher chooser
# (centibots::dispatch; read with read_dispatcher_config / read_chooser_config).
dispatcher:
  team: 0
  mode: managed            # managed | auction | auction_as_managed
  strategy: partition      # closest | farthest | clustering | partition (ours)
  start: {x_m: 0.0, y_m: 0.0}
  requeue_after_s: 30.0    # jobs of a robot silent this long go back in the queue
  # full_charge_range_m: 800.0   # set to drop jobs beyond battery * range from rankings
  auction:
    timeout_s: 2.0         # a round closes at the latest this long after it opened
    # max_bid_jobs: 20     # omit for whole rankings
  nearby:
    enabled: true
    radius_m: 6.0
    max_jobs: 4
  partition:
    max_iterations: 20
    # regions: 20          # omit for one region per robot asking for work
    rebuild_interval_s: 1.0
    job_cost_m: 5.5        # one job (stop, sweep, start again) as travel-equivalent metres
    # Link posts at the tours' ends (dispatch/link_posts.hpp); spacing_m 0: none. by_radio:
    # chains laid by the building's radio rule, else a post every spacing_m of travel.
    links: {spacing_m: 15.0, detour_m: 3.0, max_walk_m: 25.0, by_radio: true}
    # A robot on its link post is not sent after the jobs of a region whose owner has been
    # silent this long (at work out of reach, reporting through that post); 0: off.
    link_holds_for_silent_owner_after_s: 5.0
  protect:
    enabled: false
    replace_below_battery: 0.25
    guard_silent_after_s: 10.0
    # A guard known alive only from news a relieved guard carried back (its post is beyond the
    # base's radio reach) is re-checked, by sending a replacement, this long after the news.
    out_of_reach_recheck_s: 600.0
    # Posts are planned for the free robots heard within this long (post_assignment.hpp).
    plan_heard_within_s: 5.0
chooser:
  answer_timeout_s: 3.0
  retry_unreachable_after_s: 20.0
  retry_empty_after_s: 10.0
