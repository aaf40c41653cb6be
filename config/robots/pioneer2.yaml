# Pioneer-like mapper (the paper's mapping team: 6 ActiveMedia P2-A2 Pioneers with lasers).
# Sources and assumptions: pioneer2() in sim_world/src/robot_type.cpp.
base: pioneer2
name: pioneer2
radius_m: 0.25            # ~44 x 38 cm body, circumscribed disc
max_speed_mps: 0.75       # hardware ~1.6 m/s; mapping runs stay slower
max_accel_mps2: 0.3       # ARIA p2dx TransAccel 300 mm/s^2
max_turn_rate_radps: 1.745
max_angular_accel_radps2: 1.745
waypoint_tolerance_m: 0.15
laser:
  enabled: true           # SICK LMS200
  beam_count: 181         # 180 deg at 1 deg
  fov_rad: 3.14159
  max_range_m: 8.0        # 8 m / mm mode
  range_noise_sigma_m: 0.01
  rate_hz: 5.0            # over the 38.4 kbaud serial link
camera:
  enabled: false
battery:
  capacity_j: 311040.0    # three 12 V 7.2 Ah packs
  idle_w: 30.0            # computer + laser (assumption)
  drive_j_per_m: 25.0
  turn_j_per_rad: 5.0
