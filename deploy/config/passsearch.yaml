# tiki-passsearch: finds the passes a teammate wins, for every world state.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-passsearch --print_defaults); a test checks they agree.
shard: 0/1  # K/N: this process's share of the directions out of N
backend: auto  # -: auto (CUDA when present), cpu or cuda
threads: 0  # -: CPU backend threads; 0: every core
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes)
directions: 128  # -: kick directions over the full circle (live)
speeds: 64  # -: kick speeds searched (live)
speed_min: 1  # m/s: slowest kick searched (live)
speed_max: 6.5  # m/s: fastest kick searched (never above the physics file's ball.max_speed) (live)
flat: true  # -: search flat kicks (live)
chip: true  # -: search chip kicks (live)
margin: 0.1  # s: a teammate must be first by more than this (live)
w_time: 1  # 1/s: weight of the receiving time (live)
w_shot_angle: 1  # -: weight of the open shot angle (live)
w_goal_distance: 1  # -: weight of the distance to goal (live)
w_refraction: 0.5  # -: weight of the refraction angle (live)
w_margin: 1  # 1/s: weight of the time margin (live)
domain: 0  # -: DDS domain id of our team's stack
# instance: passsearch  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -: trace, debug, info, warn or error
