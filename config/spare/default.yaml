# SPARE (task inference) settings; see spare/include/centibots/spare/*.hpp for each field.
spare:
  sensor_range_m: 5.0            # camera range R: added-vertex spacing, c5, coverage
  visibility_min_seen_fraction: 0.8
  graph:
    robot_radius_m: 0.2
    extra_vertex_spacing_ratio: 0.5   # added vertices every 0.5 R along each edge (fig. 7)
    merge_length_m: 0.6
    spur_min_length_m: 0.6
    spur_clearance_ratio: 1.0
    working_resolution_m: 0.1
    max_unseen_fraction: 0.005      # completeness: add off-skeleton vertices until <= 0.5 % unseen
    max_coverage_vertices: 200
    corridor_half_width_min_m: 0.45
    corridor_half_width_max_m: 1.6
    corridor_min_length_m: 8.0
  costs:
    # c5 on (d - R) / R: overlap is penalised, d in (0.7 R, R] rewarded, farther neutral;
    # an unallocated vertex no robot sees costs c5_uncovered_cost (c5's deallocate value).
    c5_intervals:
      - {max_ratio: -0.6, cost: 4.0}
      - {max_ratio: -0.3, cost: 1.0}
      - {max_ratio: 0.0, cost: -2.0}
    c5_far_cost: 0.0
    # w5 x c5_uncovered_cost must exceed what one more robot beyond N_R* costs on a dead-end
    # vertex farther than R from the others (w10 + w8 (N_Emax - 1) = 30 + 2 x 5 with the
    # search weights), or a dead-end room no other vertex sees stays unsearched once the
    # count is reached (with 3.0, willow_garage's search placement saw 0.979 of the floor).
    c5_uncovered_cost: 4.5
    ooi_threshold_m: 6.0           # c7: path distance to the OOI
  annealing:
    cooling_steps: 60
    min_moves: 5000                # small TGs get more picks per level
    picks_per_vertex: 0.2          # the paper's n per level is 1.0; see annealer.hpp
    kicks_per_robot: 3
    min_kick_moves: 20000          # then more kicks up to this many toggles (small TGs)
    coverage_window_size: 7        # windows around unseen vertices (see annealer.hpp)
    coverage_window_robots: 3
    crossover_parents: 2           # runs combined by partition crossover (see annealer.hpp)
    parent_kick_share: 0.5         # each parent's share of the kicks
    greedy_parent: true            # the last parent anneals from the greedy allocation (see annealer.hpp)
    child_rounds: 2                # then rounds of kicks on copies of the child, crossed back
    child_copies: 2
    child_kick_share: 0.25         # each copy's share of the kicks
    threads: 2                     # the parents and copies in parallel; same placement for any count
    initial_acceptance: 0.03
    relocate_probability: 0.6
    relocate_local_fraction: 1.0
    greedy_start: false            # the paper's random start
    greedy_guard: true             # the polished greedy allocation competes: never worse than greedy
    polish: true
  # Each weight vector is a task type (paper, 3.1). w1..w10 = c1..c10.
  missions:
    search:
      weights: {c1: 0, c2: 0, c3: 0, c4: 0, c5: 10, c6: 0, c7: 0, c8: 2, c9: 0, c10: 30}
    protect:
      weights: {c1: 4, c2: 0, c3: 0, c4: 0, c5: 6, c6: 8, c7: 10, c8: 1, c9: 4, c10: 30}
