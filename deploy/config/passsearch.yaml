# tiki-passsearch: finds the passes a teammate wins, the open shot and the running points, for every world state.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-passsearch --print_defaults); a test checks they agree.
shard: 0/1  # K/N: this process's share out of N: directions and rays in blocks, zones with index % N == K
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
w_shot_angle: 8  # -: weight of the open shot angle (live)
w_goal_distance: 6  # -: weight of the distance to goal (live)
w_refraction: 0.5  # -: weight of the refraction angle (live)
w_margin: 1  # 1/s: weight of the time margin (live)
shot_rays: 32  # -: rays across their goal mouth, all shards together (at most 64) (live)
shot_speed: 5.5  # m/s: the shot's flat kick speed judged (at most what the skills kick: the rule's 6.5 less their margin) (live)
run_step: 0.1  # m: running grid step (the paper's 0.1; coarser where a zone would pass 4096 points) (live)
run_ball_distance: 3  # m: preferred distance of a runner to the ball (live)
run_pass_speed: 4  # m/s: speed of the pass judged for the danger criterion (live)
run_w_goal_distance: 1  # -: running: weight of the distance to their goal (live)
run_w_ball_distance: 0.5  # -: running: weight of the distance to the ball (live)
run_w_shot_angle: 1  # -: running: weight of the open angle to their goal (live)
run_w_guard_time: 0.5  # 1/s: running: weight of their guards' time to P and Q (live)
run_w_pass_danger: 2  # -: running: penalty where an opponent takes the pass first (live)
zone_ahead: 0.5  # m: zones I and II start this far ahead of the ball (live)
zone_near_depth: 2.5  # m: depth of zones I and II (the near row) (live)
zone_far_depth: 2  # m: depth of zones III and IV (before their defense area) (live)
zone_min_depth: 1  # m: least depth of a row with the ball deep in their half (live)
zone_margin: 0.2  # m: zones keep this far from the touch lines and defense areas (live)
domain: 0  # -: DDS domain id of our team's stack
# instance: passsearch  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
