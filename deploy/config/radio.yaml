# tiki-radio: sends every robot's newest control/command at a fixed rate; publishes radio/feedback.
# Each line: value  # unit, default: meaning. Flags (--name=value) override; "live" ones also change
# at run time over system/parameter.
backend: sim                # -, default sim: SSL simulation protocol over UDP (the only backend so far)
our_color: blue             # -, default blue: blue or yellow, which of the simulator's robot ports we command
sim_address: 127.0.0.1      # IPv4, default 127.0.0.1: the simulator's address
sim_blue_port: 10301        # UDP port, default 10301: the simulator's blue robot control port
sim_yellow_port: 10302      # UDP port, default 10302: the simulator's yellow robot control port
bind_address: 127.0.0.1     # IPv4, default 127.0.0.1: local address the packets leave from (any free port)
rate_hz: 100                # Hz, default 100: how often every robot's command is sent
command_timeout_s: 0.1      # s, default 0.1, live: a robot whose newest command is older than this is sent a stop
max_speed_mps: 4.0          # m/s, default 4.0, live: commands faster than this (|forward, left|) are dropped
max_angular_radps: 10.0     # rad/s, default 10.0, live: commands turning faster than this are dropped
max_kick_speed_mps: 6.5     # m/s, default 6.5, live: commands kicking harder than this are dropped
chip_angle_deg: 45          # deg, default 45, live: kick angle sent for a chip kick (flat kicks send 0)
max_dribbler_rpm: 10000     # rpm, default 10000, live: dribbler speed sent for dribbler 1.0 (scaled linearly)
response_timeout_s: 1.0     # s, default 1.0, live: no reply from the simulator for this long: degraded (0: never)
