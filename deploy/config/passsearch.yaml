# tiki-passsearch: world/state -> pass/map (the paper's DPPS, gpu_search/).
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
shard: 0/1  # K/N, default 0/1: this process's share of the directions out of N
backend: auto  # -, default auto: auto (CUDA when present), cpu or cuda
threads: 0  # -, default 0: CPU backend threads; 0: every core
# physics: <deploy>/config/physics.yaml  # path, default <deploy>/config/physics.yaml: the shared physics parameters (ball, robot classes)
directions: 128  # -, default 128: kick directions over the full circle (live)
speeds: 64  # -, default 64: kick speeds searched (live)
speed_min: 1  # m/s, default 1: slowest kick searched (live)
speed_max: 6.5  # m/s, default 6.5: fastest kick searched (live)
flat: true  # -, default true: search flat kicks (live)
chip: true  # -, default true: search chip kicks (live)
chip_elevation_deg: 45  # deg, default 45: chip kick elevation (live)
margin: 0.1  # s, default 0.1: a teammate must be first by more than this (live)
w_time: 1  # 1/s, default 1: weight of the receiving time (live)
w_shot_angle: 1  # -, default 1: weight of the open shot angle (live)
w_goal_distance: 1  # -, default 1: weight of the distance to goal (live)
w_refraction: 0.5  # -, default 0.5: weight of the refraction angle (live)
w_margin: 1  # 1/s, default 1: weight of the time margin (live)
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: passsearch  # -, default passsearch: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
