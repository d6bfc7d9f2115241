# The physics every predicting process shares (world model, pass search, decision, skills, sim):
# one ball and two robot classes. Each line: value  # unit, default: meaning.
# The vision's ball models (SSL_GeometryModels), when sent, replace the ball's decelerations,
# k_switch and chip dampings.
ball:
  radius: 0.0215                # m, default 0.0215: ball radius
  acc_slide: 3.0                # m/s^2, default 3.0: deceleration while sliding after a flat kick
  acc_roll: 0.3                 # m/s^2, default 0.3: deceleration while rolling
  k_switch: 0.7142857142857143  # -, default 5/7: sliding turns into rolling at this fraction of the kick speed
  max_speed: 6.5                # m/s, default 6.5: the rule's ball speed limit
  gravity: 9.81                 # m/s^2, default 9.81: gravity, for chips
  chip_damping_xy_first: 0.75   # -, default 0.75: horizontal speed kept at a chip's first landing
  chip_damping_xy_others: 0.95  # -, default 0.95: horizontal speed kept at each later landing
  chip_damping_z: 0.5           # -, default 0.5: vertical speed kept at each landing
  chip_min_hop_height: 0.01     # m, default 0.01: a hop lower than this counts as rolling
ours:
  radius: 0.09                  # m, default 0.09: robot radius
  height: 0.15                  # m, default 0.15: robot height (a chip above it passes)
  max_speed: 3.0                # m/s, default 3.0: top speed
  max_accel: 3.0                # m/s^2, default 3.0: acceleration
  max_brake: 5.0                # m/s^2, default 5.0: braking deceleration
  reaction_time: 0.1            # s, default 0.1: delay before a robot reacts
  dribbler_reach: 0.0           # m, default 0.0: extra reach when receiving with the dribbler
theirs:
  radius: 0.09                  # m, default 0.09: robot radius
  height: 0.15                  # m, default 0.15: robot height
  max_speed: 3.0                # m/s, default 3.0: top speed assumed for opponents
  max_accel: 3.0                # m/s^2, default 3.0: acceleration assumed for opponents
  max_brake: 5.0                # m/s^2, default 5.0: braking assumed for opponents
  reaction_time: 0.1            # s, default 0.1: delay before an opponent reacts
  dribbler_reach: 0.0           # m, default 0.0: extra reach of an opponent's dribbler
