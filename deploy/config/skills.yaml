# tiki-skills: turns every robot's intent into velocity commands.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-skills --print_defaults); a test checks they agree.
max_angular: 6  # rad/s: turn rate limit (live)
command_latency: 0  # s: from sending a command to its effect on the robot: motion plans from where the robot will be then (live)
intent_timeout: 0.5  # s: an intent older than this is not followed: the robot stops
world_timeout: 0.25  # s: a world state captured longer ago than this stops every robot
stop_distance: 0.5  # m: the rules' distance to the ball when an intent keeps off it without a radius
defense_margin: 0.2  # m: kept between a robot's body and their defense area (the rules')
kick_approach: 0.12  # m: behind the ball, where a kick lines up (live)
align_tolerance: 0.02  # rad: heading error on the kick line at which the kicker arms (live)
kick_push_speed: 0.8  # m/s: speed onto the ball while the kicker is armed (live)
kick_speed_margin: 0.9  # m/s: a kick stays this far below the rules' ball speed limit (the robot's own speed adds to it)
dribble_speed: 0.5  # m/s: speed with the ball at the dribbler (live)
place_clearance: 0.12  # m: between a placed ball and the robot's front once it backed off (the rules ask 0.05) (live)
place_backoff_speed: 0.3  # m/s: backing off a placed ball (live)
plan_horizon: 1.5  # s: motion rolled out and checked against every robot's predicted position (live)
plan_step: 0.05  # s: between two checks of a rolled-out way (live)
robot_margin: 0.06  # m: kept between two robots' bodies on a planned way (live)
speed_margin: 0.06  # s: the margin between robots grows by this times their relative speed (live)
crash_margin: 0.5  # m/s: the closing speed on another robot at contact stays this far below the rules' crash speed (live)
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes)
domain: 0  # -: DDS domain id of our team's stack
# instance: skills  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
