# tiki-gc: the test rig's game controller: runs a match from sim/truth or the cameras.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-gc --print_defaults); a test checks they agree.
group: 224.5.23.1  # IPv4: multicast group of the Referee packets
port: 10003  # UDP port: Referee packets' port
interface: lo  # -: network interface the packets are sent on
rate_hz: 10  # Hz: Referee packets per second (also at once on a change)
sim_address: 127.0.0.1  # IPv4: the simulator's control address
sim_control_port: 10300  # UDP port: the simulator's control port
bind_address: 127.0.0.1  # IPv4: local address of the socket that talks to the simulator
truth_source: sim  # -: what the referee watches: sim (tiki-sim's sim/truth) or vision (the cameras' SSL-Vision packets, filtered as tiki's world model does: any simulator that speaks the league's protocols, or a field)
vision_group: 224.5.23.2  # IPv4: multicast group of the SSL-Vision packets (truth_source vision)
vision_port: 10020  # UDP port: SSL-Vision packets' port (truth_source vision)
vision_interface: lo  # -: network interface the SSL-Vision packets arrive on
truth_timeout_s: 1  # s: no truth (sim/truth, or vision frames) for this long: degraded
half_s: 300  # s: length of each half
half_time_s: 300  # s: break between the halves
halt_s: 1  # s: HALT before each half's first STOP
stop_s: 3  # s: STOP before each kickoff or free kick
kickoff_delay_s: 2  # s: PREPARE_* at least (and STOP after a placement) before the game goes on
prepare_timeout_s: 10  # s: PREPARE_* at most: NORMAL_START even when the robots are not in position
free_kick_time_s: 5  # s: a kickoff or free kick not in play after this: FORCE_START
no_progress_s: 5  # s: the ball at rest in play this long: FORCE_START
penalty_time_s: 10  # s: a penalty not scored in this time failed
placement_time_s: 30  # s: a team's time to place the ball
blue_can_place: true  # -: blue places the ball itself (else the rig does)
yellow_can_place: true  # -: yellow places the ball itself (else the rig does)
first_kickoff: blue  # -: team kicking off the first half
blue_on_positive_half: false  # -: blue defends the +x half in the first half (sides swap at half time)
blue_name: tiki blue  # -: blue team's name
yellow_name: tiki yellow  # -: yellow team's name
blue_goalkeeper: 0  # id: blue goalkeeper's robot id
yellow_goalkeeper: 0  # id: yellow goalkeeper's robot id
max_allowed_bots: 11  # -: robots allowed per team
timeouts: 4  # -: timeouts per team
timeout_time_s: 300  # s: timeout time per team
timeout_length_s: 60  # s: how long a team's timeout lasts (at most its time left)
timeout_requests: ""  # team:s,...: timeouts the teams ask for, by the match's clock (e.g. blue:60,yellow:200); empty: none
field_length_m: 12  # m: goal line to goal line
field_width_m: 9  # m: touch line to touch line
goal_width_m: 1.8  # m: between the goal posts
goal_height_m: 0.155  # m: a ball above this misses the goal
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes): the ball and our robots (fouls, the possession times)
placement_tolerance_m: 0.15  # m: a placed ball lies within this of its spot (else placed or teleported again)
placement_retry_s: 0.5  # s: wait after a repeated teleport
placement_attempts: 5  # -: repeated teleports before the restart goes ahead anyway
stop_speed_max_mps: 1.5  # m/s: robot speed limit in STOP
kick_speed_max_mps: 6.5  # m/s: ball speed limit
duration: 0  # s: stop after this long; 0: run until SIGINT/SIGTERM
end_with_match: false  # -: exit (code 0) once the match is over (POST_GAME)
summary: ""  # path: write the match summary (JSON) here on exit
domain: 0  # -: DDS domain id of our team's stack
# instance: gc  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
