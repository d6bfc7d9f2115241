# The physics every predicting and driving process shares (world model, pass search, decision,
# skills, radio, sim): one ball and two robot classes, ours (what our robots do) and theirs (what
# opponents are assumed to do). The vision's ball models (SSL_GeometryModels), when sent,
# replace the ball's decelerations, k_switch and chip dampings. Made from the declarations in
# services/common/src/physics.cpp (a test checks they agree). Each line: value  # unit: meaning.
ball:
  radius: 0.0215  # m: ball radius
  acc_slide: 3  # m/s^2: deceleration while sliding after a flat kick
  acc_roll: 0.3  # m/s^2: deceleration while rolling
  k_switch: 0.7142857142857143  # -: sliding turns into rolling at this fraction of the kick speed
  max_speed: 6.5  # m/s: the rule's ball speed limit: no kick is asked or sent faster
  gravity: 9.81  # m/s^2: gravity, for chips
  chip_damping_xy_first: 0.75  # -: horizontal speed kept at a chip's first landing
  chip_damping_xy_others: 0.95  # -: horizontal speed kept at each later landing
  chip_damping_z: 0.5  # -: vertical speed kept at each landing
  chip_min_hop_height: 0.01  # m: a hop lower than this counts as rolling
ours:
  radius: 0.09  # m: robot radius
  height: 0.15  # m: robot height (a chip above it passes)
  max_speed: 3  # m/s: top speed
  max_accel: 3  # m/s^2: acceleration
  max_brake: 5  # m/s^2: braking deceleration
  reaction_time: 0.1  # s: delay before a robot reacts
  dribbler_reach: 0  # m: extra reach when receiving with the dribbler
  chip_elevation: 0.7853981633974483  # rad: elevation of a chip kick above the ground
  max_angular_accel: 30  # rad/s^2: turning acceleration
  center_to_dribbler: 0.0795  # m: centre to the dribbler bar, where the ball touches it and the kicker fires (may lie inside the hull's front)
  dribbler_width: 0.07  # m: width of the dribbler bar, where the ball is held and kicked
  kick_flat_max: 6.5  # m/s: the flat kicker's top ball speed (from a standing robot)
  kick_chip_max: 6.5  # m/s: the chip kicker's top ball speed (from a standing robot)
theirs:
  radius: 0.09  # m: robot radius
  height: 0.15  # m: robot height (a chip above it passes)
  max_speed: 3  # m/s: top speed
  max_accel: 3  # m/s^2: acceleration
  max_brake: 5  # m/s^2: braking deceleration
  reaction_time: 0.1  # s: delay before a robot reacts
  dribbler_reach: 0  # m: extra reach when receiving with the dribbler
  chip_elevation: 0.7853981633974483  # rad: elevation of a chip kick above the ground
  max_angular_accel: 30  # rad/s^2: turning acceleration
  center_to_dribbler: 0.0795  # m: centre to the dribbler bar, where the ball touches it and the kicker fires (may lie inside the hull's front)
  dribbler_width: 0.07  # m: width of the dribbler bar, where the ball is held and kicked
  kick_flat_max: 6.5  # m/s: the flat kicker's top ball speed (from a standing robot)
  kick_chip_max: 6.5  # m/s: the chip kicker's top ball speed (from a standing robot)
# A robot of ours built differently (a real robot whose dribbler sits elsewhere) gets a section
# ours_<id> (id 0..15) holding only what differs from ours, for example:
# ours_3:
#   center_to_dribbler: 0.07
