# tiki-sim: the field simulator. SSL simulation protocol in (UDP), SSL-Vision wrapper packets out
# (UDP multicast), like grSim and the ER-Force simulator.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
# The ball and the robots' size and motion limits are not here: they come from the shared physics
# file (deploy/config/physics.yaml: ball, and the "ours" class for every robot of both teams), so
# the sim moves them as every other process predicts them; its ball numbers also go out as the
# vision geometry's ball models.

# --- World ---
division: A                   # -, default A: field size, A (12 x 9 m) or B (9 x 6 m)
robots_per_team: 6            # -, default 6: robots of each team at the start (0..16), ids 0..N-1
blue_on_positive_half: false  # -, default false: blue starts on (and defends) the +x half; false: the -x half
step_hz: 200                  # Hz, default 200: physics steps per simulated second
simulation_speed: 1           # -, default 1: simulated seconds per real second at the start (0 pauses; the control port can change it)
# physics: <deploy>/config/physics.yaml  # path, default <deploy>/config/physics.yaml: the shared physics parameters: the ball, and the 'ours' robot class for every robot of both teams

# --- What only the simulator needs (turning, the kicker, the front, the walls) ---
robot_angular_acc_radps2: 30        # rad/s^2, default 30: robot angular acceleration limit
robot_angular_speed_max_radps: 10   # rad/s, default 10: robot angular speed limit
kick_speed_max_mps: 0               # m/s, default 0: kick speeds are clamped here; 0: the physics file's ball max_speed (the rules' limit)
robot_front_half_angle_rad: 0.45    # rad, default 0.45: half the angle of the robot's front (dribbler, kicker) seen from its centre
ball_wall_restitution: 0.5          # -, default 0.5: share of its speed towards a wall the ball keeps after bouncing (also off a goal's posts and outside)
command_latency_s: 0                # s, default 0: robot command latency: a command takes effect this long (simulated time) after it arrived

# --- Goals (width and depth are the division's) ---
goal_restitution: 0.02              # -, default 0.02: share of its speed towards a goal's inside wall the ball keeps (the goal's damping material): a ball shot in stays in
goal_friction: 0.5                  # -, default 0.5: share of its speed along a goal's inside wall the ball loses there (0..1)
goal_wall_thickness_m: 0.02         # m, default 0.02: thickness of the goals' back and side walls (and posts)
goal_height_m: 0.155                # m, default 0.155: height of the goals' walls: a ball above it flies over

# --- Vision ---
camera_count: 4                     # -, default 4: cameras, 1..8 (4: quadrants numbered as grSim does)
camera_overlap_m: 0.3               # m, default 0.3: width of the band around a split line both cameras see
camera_height_m: 4                  # m, default 4: camera height above the field
vision_rate_hz: 60                  # Hz, default 60: frames per simulated second, each camera
geometry_period_s: 3                # s, default 3: simulated time between geometry packets
vision_position_noise_m: 0          # m, default 0: std. dev. of Gaussian noise on detected positions (live)
vision_orientation_noise_rad: 0     # rad, default 0: std. dev. of Gaussian noise on robot headings (live)
vision_latency_s: 0                 # s, default 0: vision latency: packets leave this long (simulated time) after their capture time; t_sent says so, t_capture stays the capture
vision_missed_detection: 0          # -, default 0: probability (0..1) that an object is missing from one camera's frame, drawn per object and camera (live)
seed: 1                             # -, default 1: noise and missed-detection generator seed (same seed, same frames)
truth_rate_hz: 100  # Hz, default 100: how often the ground truth goes out on sim/truth (simulated time)

# --- Network (defaults stay on loopback) ---
bind_address: 127.0.0.1             # IPv4, default 127.0.0.1: address the simulation-protocol ports listen on
control_port: 10300                 # -, default 10300: simulator control (SimulatorCommand)
blue_port: 10301                    # -, default 10301: blue robot control (RobotControl)
yellow_port: 10302                  # -, default 10302: yellow robot control (RobotControl)
grsim_port: 20011                   # -, default 20011: grSim's legacy commands and replacement (grSim_Packet)
vision_address: 224.5.23.2          # IPv4, default 224.5.23.2: vision multicast group
vision_port: 10020                  # -, default 10020: vision multicast port (simulators use 10020)
vision_interface: lo                # -, default lo: interface vision is sent on

# --- Common ---
domain: 0  # -, default 0: DDS domain id (tiki-sim only publishes system/status there)
# instance: sim  # -, default sim: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
