# tiki-radio: sends every robot's newest control/command as soon as a world state's commands are in; publishes radio/feedback.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-radio --print_defaults); a test checks they agree.
backend: sim  # -: sim: SSL simulation protocol over UDP; serial: the radio dongle on a serial line; grsim: grSim's legacy command port
our_color: blue  # -: blue or yellow: which of the simulator's robot ports we command
sim_address: 127.0.0.1  # IPv4: the simulator's address
sim_blue_port: 10301  # UDP port: simulator's blue robot control
sim_yellow_port: 10302  # UDP port: simulator's yellow robot control
sim_control_port: 10300  # UDP port: simulator control: our robots' specs (physics file) go there (sim backend)
robot_specs_period_s: 5  # s: sim backend: our robots' specs are sent at start and this often, so a simulator started later gets them (0: never)
grsim_address: 127.0.0.1  # IPv4: grSim's address
grsim_port: 20011  # UDP port: grSim's legacy command port
bind_address: 127.0.0.1  # IPv4: local address the packets leave from (any free port)
serial_device: /dev/ttyACM0  # path: the radio dongle's serial device
serial_baud: 460800  # baud: the serial line's speed (USB dongles ignore it); a full team at 100 Hz needs about 205 kbaud
serial_retry_s: 1  # s: a dongle that cannot be opened or went away is tried again after this long
send_on: set  # -: set: a packet as soon as one world state's commands are all in (the timer only resends after resend_s); tick: a packet every 1/rate_hz (fixed rate)
set_wait_s: 0.002  # s: send_on set: a set still incomplete this long after its first command goes out anyway (live)
resend_s: 0.05  # s: send_on set: nothing sent for this long, the timer sends (stale robots get stops) (live)
rate_hz: 100  # Hz: the send timer's rate: every packet with send_on tick, the watchdog with send_on set
command_timeout_s: 0.08  # s: a robot whose newest command is older than this is sent a stop (live)
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes): commands faster than the robots' top speed (ours.max_speed, plus speed_margin_mps) or kicking harder than ball.max_speed are dropped; a chip is sent at ours.chip_elevation
speed_margin_mps: 1  # m/s: commands up to this much faster than the robots' top speed still pass (a controller may briefly ask more than a robot can do; the robot clips it) (live)
max_angular_radps: 10  # rad/s: commands turning faster than this are dropped (live)
max_dribbler_rpm: 10000  # rpm: dribbler speed sent for dribbler 1.0 (scaled linearly; sim only) (live)
charge_kickers: true  # -: robots with a fresh command may charge their kickers (serial) (live)
charge_in_halt: false  # -: and may go on charging during HALT (serial) (live)
response_timeout_s: 1  # s: no reply from the simulator or the robots for this long: degraded (0: never; grsim sends none) (live)
domain: 0  # -: DDS domain id of our team's stack
# instance: radio  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
