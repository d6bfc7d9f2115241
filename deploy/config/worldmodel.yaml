# tiki-worldmodel: camera frames to one world state in our frame (we attack +x).
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-worldmodel --print_defaults); a test checks they agree.
our_color: blue  # -: our team's colour: blue or yellow
defend_positive_x: false  # -: our half until the referee says which one we defend
camera_timeout_s: 0.1  # s: a camera frame older than this (vs the newest) is left out
keep_lost_s: 0.5  # s: how long an object not seen is kept
max_prediction_s: 0.1  # s: the state is predicted to now, at most this far past the newest frame
robot_noise_m: 0.003  # m: position noise of a robot's detection
ball_noise_m: 0.003  # m: position noise of the ball's detection
command_latency_s: 0  # s: from a command's issue to its effect on our robot: its set point predicts the robot from then
command_accel_noise: 4  # m/s^2: what a robot following our set point does beyond it (the filter's process noise then)
measure_latency: true  # -: take off every capture time what our robots' starts say the vision's stamps leave out of its delay
late_window_s: 0.1  # s: a camera frame captured this long before the newest is still fused; older ones are dropped
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes)
domain: 0  # -: DDS domain id of our team's stack
# instance: worldmodel  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
