# AmigoBot-like searcher (the paper's search team: 97 ActiveMedia AmigoBots with a camera).
# Values repeat the defaults in sim_world/include/centibots/world/robot_type.hpp, where each
# one gives its source or says it is an assumption; edit here to tune a run.
base: amigobot
name: amigobot
radius_m: 0.14            # ~28 cm body as a disc
max_speed_mps: 0.75       # AmigoBot datasheet top speed
max_accel_mps2: 0.5       # ARIA-style default (assumption)
max_turn_rate_radps: 1.745   # 100 deg/s, ARIA-style default (assumption)
max_angular_accel_radps2: 1.745
waypoint_tolerance_m: 0.1
has_bumper: true
laser:
  enabled: false          # searchers carry sonar and a camera, no laser
camera:
  enabled: true
  fov_rad: 1.047          # 60 deg webcam lens (assumption)
  max_range_m: 5.0        # OOI recognisable in a low-resolution image (assumption)
  rate_hz: 2.0
odometry:
  distance_sigma_per_m: 0.0   # exact by default; set e.g. 0.02 for wheel slip
  yaw_sigma_per_rad: 0.0
battery:
  capacity_j: 90720.0     # 12 V 2.1 Ah sealed lead-acid
  idle_w: 8.0             # ~3 h idle, the vendor's run time (assumption)
  drive_j_per_m: 10.0
  turn_j_per_rad: 2.0
  radio_j_per_byte: 1.0e-6    # 802.11b card ~1.4 W at 11 Mbit/s
  initial_level: 1.0
