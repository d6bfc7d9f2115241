# tiki-radio: sends every robot's newest control/command at a fixed rate; publishes radio/feedback.
# Each line: value  # unit, default: meaning. Flags (--name=value) override; "live" ones also change
# at run time over system/parameter.
backend: sim                # -, default sim: sim (SSL simulation protocol over UDP), serial (the radio dongle on a serial line), grsim (grSim's legacy command port)
our_color: blue             # -, default blue: blue or yellow, which of the simulator's robot ports we command
sim_address: 127.0.0.1      # IPv4, default 127.0.0.1: the simulator's address
sim_blue_port: 10301        # UDP port, default 10301: the simulator's blue robot control port
sim_yellow_port: 10302      # UDP port, default 10302: the simulator's yellow robot control port
grsim_address: 127.0.0.1    # IPv4, default 127.0.0.1: grSim's address
grsim_port: 20011           # UDP port, default 20011: grSim's legacy command port
bind_address: 127.0.0.1     # IPv4, default 127.0.0.1: local address the packets leave from (any free port)
serial_device: /dev/ttyACM0 # path, default /dev/ttyACM0: the radio dongle's serial device
serial_baud: 460800         # baud, default 460800: the serial line's speed (USB dongles ignore it); 16 robots at 100 Hz need about 205 kbaud
serial_retry_s: 1.0         # s, default 1.0: a dongle that cannot be opened or went away is tried again after this long
rate_hz: 100                # Hz, default 100: how often every robot's command is sent
command_timeout_s: 0.1      # s, default 0.1, live: a robot whose newest command is older than this is sent a stop
# physics: <deploy>/config/physics.yaml  # path, default <deploy>/config/physics.yaml: the shared physics parameters: commands faster than the robots' top speed (ours.max_speed, plus speed_margin_mps) or kicking harder than ball.max_speed are dropped
speed_margin_mps: 1.0       # m/s, default 1.0, live: commands up to this much faster than the robots' top speed still pass (a controller may briefly ask more than a robot can do; the robot clips it)
max_angular_radps: 10.0     # rad/s, default 10.0, live: commands turning faster than this are dropped
chip_angle_deg: 45          # deg, default 45, live: kick angle sent for a chip kick (flat kicks send 0)
max_dribbler_rpm: 10000     # rpm, default 10000, live: dribbler speed sent for dribbler 1.0 (scaled linearly; sim only)
charge_kickers: true        # -, default true, live: robots with a fresh command may charge their kickers (serial)
charge_in_halt: false       # -, default false, live: and may go on charging during HALT (serial)
response_timeout_s: 1.0     # s, default 1.0, live: no reply from the simulator or the robots for this long: degraded (0: never; grsim sends none)
