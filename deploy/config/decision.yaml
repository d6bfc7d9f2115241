# tiki-decision: decides what every robot of ours does (a decider).
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-decision --print_defaults); a test checks they agree.
strength: 10  # -: ownership strength: the strongest live decider owns the robots
play_without_referee: false  # -: before any referee packet: play (true) or keep the robots halted (false)
shot_open_angle: 0.06  # rad: shoot only when the safe part of the goal is this wide
shot_margin: 0.05  # s: ... and the ball beats every opponent to the goal line by this
fallback_shot_rays: 16  # -: rays of the decider's own shot search when shot/map is stale
pass_min_score: -8  # -: a pass must score at least this
pass_min_distance: 1  # m: a shorter pass is no pass (its receiver is at the ball)
pass_min_margin: 0.15  # s: a pass's receiver must beat the first opponent by this
chip_margin: 0.2  # -: a chip is taken only when it outscores the best flat pass by this
receive_buffer: 0.3  # s: the receiver should be in place this long before the ball
pass_min_speed: 1.5  # m/s: the passing power never kicks softer
hold_invalid_frames: 6  # -: world states a held pass may look invalid before it is dropped
lane_tolerance: 0.2  # rad: the pass map still holds the held pass's lane within this
redirect_max_angle: 1.1  # rad: the receiver redirects at the goal in one touch when the refraction angle (ball's origin to target, at the receiver) is smaller
dribble_distance: 0.7  # m: how far a kept ball is taken (the rules allow 1 m)
keep_max_s: 1  # s: keeping the ball this long at the feet: the best kick there is
shot_zone: 3.5  # m: a ball this near their goal is kept for a shot (up to keep_max_s), not passed out of this distance
role_hysteresis: 0.4  # s: a role's holder keeps it unless another arrives this much sooner
runner_hysteresis: 0.05  # -: a runner keeps its point unless the zone's best scores this much more
mark_gap: 0.35  # m: a marker's distance from its opponent, towards the ball
mark_max_x: 1  # m: opponents beyond this x (towards their goal) are not marked
max_map_lag: 12  # -: world states a map may lag behind before it is stale
max_map_shift: 0.3  # m: the ball may have moved this far since a shot map
kick_deadline_margin: 1.2  # s: a free kick leaves this long before its time runs out
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes): the ball and both robot classes (arrival times, passing power, SBIP)
domain: 0  # -: DDS domain id of our team's stack
# instance: decision  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
