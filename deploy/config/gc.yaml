# tiki-gc: the test rig's game controller. Reads the simulator's ground truth (sim/truth, DDS),
# runs the match and sends Referee packets by UDP multicast like the league's game controller;
# places the ball through the simulator's control port (SimulatorCommand teleport_ball).
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.

# --- Network (defaults stay on loopback) ---
group: 224.5.23.1              # IPv4, default 224.5.23.1: multicast group of the Referee packets
port: 10003                    # UDP port, default 10003: Referee packets' port
interface: lo                  # -, default lo: network interface the packets are sent on
rate_hz: 10                    # Hz, default 10: Referee packets per second (also at once on a change)
sim_address: 127.0.0.1         # IPv4, default 127.0.0.1: the simulator's control address
sim_control_port: 10300        # UDP port, default 10300: the simulator's control port
bind_address: 127.0.0.1        # IPv4, default 127.0.0.1: local address of the socket that talks to the simulator
truth_timeout_s: 1             # s, default 1: no sim/truth for this long: degraded

# --- The match ---
half_s: 300                    # s, default 300: length of each half
half_time_s: 300               # s, default 300: break between the halves
halt_s: 1                      # s, default 1: HALT before each half's first STOP
stop_s: 3                      # s, default 3: STOP before each kickoff or free kick
kickoff_delay_s: 3             # s, default 3: from PREPARE_KICKOFF to NORMAL_START
first_kickoff: blue            # -, default blue: team kicking off the first half
blue_on_positive_half: false   # -, default false: blue defends the +x half in the first half (sides swap at half time)
blue_name: tiki blue           # -, default tiki blue: blue team's name
yellow_name: tiki yellow       # -, default tiki yellow: yellow team's name
blue_goalkeeper: 0             # id, default 0: blue goalkeeper's robot id
yellow_goalkeeper: 0           # id, default 0: yellow goalkeeper's robot id
max_allowed_bots: 11           # -, default 11: robots allowed per team
timeouts: 4                    # -, default 4: timeouts per team
timeout_time_s: 300            # s, default 300: timeout time per team

# --- The field and the rules (field: Division A; the ball's radius from the physics file) ---
field_length_m: 12             # m, default 12: goal line to goal line
field_width_m: 9               # m, default 9: touch line to touch line
goal_width_m: 1.8              # m, default 1.8: between the goal posts
goal_height_m: 0.155           # m, default 0.155: a ball above this misses the goal
# physics: <deploy>/config/physics.yaml  # path, default <deploy>/config/physics.yaml: the shared physics parameters (the ball's radius)
placement_offset_m: 0.2        # m, default 0.2: a ball out is placed this far inside the lines
placement_tolerance_m: 0.15    # m, default 0.15: a ball farther from its spot at the restart is teleported again
placement_retry_s: 0.5         # s, default 0.5: wait after a repeated teleport
placement_attempts: 5          # -, default 5: repeated teleports before the restart goes ahead anyway
stop_speed_max_mps: 1.5        # m/s, default 1.5: robot speed limit in STOP
stop_grace_s: 2                # s, default 2: time to slow down after STOP
kick_speed_max_mps: 6.5        # m/s, default 6.5: ball speed limit

# --- The run ---
duration: 0                    # s, default 0: stop after this long; 0: run until SIGINT/SIGTERM
summary: ""                    # path, default "": write the match summary (JSON) here on exit

# --- Common ---
domain: 0  # -, default 0: DDS domain id (the simulator's: sim/truth)
# instance: gc  # -, default gc: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
