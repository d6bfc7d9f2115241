# tiki-sim: field simulator: SSL simulation protocol in, SSL-Vision packets out.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-sim --print_defaults); a test checks they agree.
division: A  # -: field size: A (12 x 9 m) or B (9 x 6 m)
robots_per_team: 6  # -: robots of each team at the start (0..16), ids 0..N-1
blue_on_positive_half: false  # -: blue starts on (and defends) the +x half; false: the -x half
step_hz: 200  # Hz: physics steps per simulated second
simulation_speed: 1  # -: simulated seconds per real second at the start (0 pauses; the control port can change it)
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes): the ball, and the 'ours' robot class for every robot of both teams
robot_angular_acc_radps2: 30  # rad/s^2: robot angular acceleration limit
robot_angular_speed_max_radps: 10  # rad/s: robot angular speed limit
kick_speed_max_mps: 0  # m/s: kick speeds are clamped here; 0: the physics file's ball max_speed (the rules' limit)
robot_front_half_angle_rad: 0.45  # rad: half the angle of the robot's front (dribbler, kicker) seen from its centre
ball_wall_restitution: 0.5  # -: share of its speed towards a wall the ball keeps after bouncing (also off a goal's posts and outside)
goal_restitution: 0.02  # -: share of its speed towards a goal's inside wall the ball keeps (the goal's damping material): a ball shot in stays in
goal_friction: 0.5  # -: share of its speed along a goal's inside wall the ball loses there (0..1)
goal_wall_thickness_m: 0.02  # m: thickness of the goals' back and side walls (and posts)
goal_height_m: 0.155  # m: height of the goals' walls: a ball above it flies over
command_latency_s: 0  # s: robot command latency: a command takes effect this long (simulated time) after it arrived
camera_count: 4  # -: cameras (1..8; 4: quadrants in grSim's numbering)
camera_overlap_m: 0.3  # m: width of the band around a split line that both cameras see
camera_height_m: 4  # m: camera height above the field
vision_rate_hz: 60  # Hz: frames per simulated second, each camera
geometry_period_s: 3  # s: simulated time between geometry packets
vision_position_noise_m: 0  # m: standard deviation of Gaussian noise on detected positions (live)
vision_orientation_noise_rad: 0  # rad: standard deviation of Gaussian noise on detected robot headings (live)
vision_latency_s: 0  # s: vision latency: packets leave this long (simulated time) after their capture time; t_sent says so, t_capture stays the capture
vision_missed_detection: 0  # -: probability (0..1) that an object is missing from one camera's frame, drawn per object and camera (live)
seed: 1  # -: noise and missed-detection generator seed (same seed, same frames)
truth_rate_hz: 100  # Hz: how often the ground truth goes out on sim/truth (simulated time)
bind_address: 127.0.0.1  # IPv4: address the simulation-protocol ports listen on
control_port: 10300  # -: simulator control (SimulatorCommand)
blue_port: 10301  # -: blue robot control (RobotControl)
yellow_port: 10302  # -: yellow robot control (RobotControl)
grsim_port: 20011  # -: grSim's legacy commands and replacement (grSim_Packet)
vision_address: 224.5.23.2  # IPv4: vision multicast group
vision_port: 10020  # -: vision multicast port (simulators use 10020)
vision_interface: lo  # -: interface vision is sent on
domain: 0  # -: DDS domain id of our team's stack
# instance: sim  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -: trace, debug, info, warn or error
