# tiki-gc: the test rig's game controller: runs a match from sim/truth.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-gc --print_defaults); a test checks they agree.
group: 224.5.23.1  # IPv4: multicast group of the Referee packets
port: 10003  # UDP port: Referee packets' port
interface: lo  # -: network interface the packets are sent on
rate_hz: 10  # Hz: Referee packets per second (also at once on a change)
sim_address: 127.0.0.1  # IPv4: the simulator's control address
sim_control_port: 10300  # UDP port: the simulator's control port
bind_address: 127.0.0.1  # IPv4: local address of the socket that talks to the simulator
truth_timeout_s: 1  # s: no sim/truth for this long: degraded
half_s: 300  # s: length of each half
half_time_s: 300  # s: break between the halves
halt_s: 1  # s: HALT before each half's first STOP
stop_s: 3  # s: STOP before each kickoff or free kick
kickoff_delay_s: 3  # s: from PREPARE_KICKOFF to NORMAL_START
first_kickoff: blue  # -: team kicking off the first half
blue_on_positive_half: false  # -: blue defends the +x half in the first half (sides swap at half time)
blue_name: tiki blue  # -: blue team's name
yellow_name: tiki yellow  # -: yellow team's name
blue_goalkeeper: 0  # id: blue goalkeeper's robot id
yellow_goalkeeper: 0  # id: yellow goalkeeper's robot id
max_allowed_bots: 11  # -: robots allowed per team
timeouts: 4  # -: timeouts per team
timeout_time_s: 300  # s: timeout time per team
field_length_m: 12  # m: goal line to goal line
field_width_m: 9  # m: touch line to touch line
goal_width_m: 1.8  # m: between the goal posts
goal_height_m: 0.155  # m: a ball above this misses the goal
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes): the ball's radius
placement_offset_m: 0.2  # m: a ball out is placed this far inside the lines
placement_tolerance_m: 0.15  # m: a ball farther from its spot at the restart is teleported again
placement_retry_s: 0.5  # s: wait after a repeated teleport
placement_attempts: 5  # -: repeated teleports before the restart goes ahead anyway
stop_speed_max_mps: 1.5  # m/s: robot speed limit in STOP
stop_grace_s: 2  # s: time to slow down after STOP
kick_speed_max_mps: 6.5  # m/s: ball speed limit
duration: 0  # s: stop after this long; 0: run until SIGINT/SIGTERM
summary: ""  # path: write the match summary (JSON) here on exit
domain: 0  # -: DDS domain id of our team's stack
# instance: gc  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -: trace, debug, info, warn or error
