# tiki-sim: field simulator: SSL simulation protocol in, SSL-Vision packets out.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-sim --print_defaults); a test checks they agree.
division: A  # -: field size: A (12 x 9 m) or B (9 x 6 m)
robots_per_team: 6  # -: robots of each team at the start (0..16), ids 0..N-1
blue_on_positive_half: false  # -: blue starts on (and defends) the +x half; false: the -x half
step_hz: 200  # Hz: physics steps per simulated second
simulation_speed: 1  # -: simulated seconds per real second at the start (0 pauses; the control port can change it)
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes): the ball, and the 'ours' robot class for every robot of both teams (its spec: body, limits, dribbler bar, kicker) until a team sends its own
robot_mass_kg: 2.5  # kg: robot mass
robot_inertia_kgm2: 0.012  # kg m^2: robot moment of inertia about its vertical axis
robot_drive_force_n: 7.5  # N: most the wheels push the body with while speeding up (acceleration = force / mass)
robot_brake_force_n: 12.5  # N: most the wheels push with while slowing down
robot_drive_torque_nm: 0.36  # N m: most the wheels turn the body with (angular acceleration = torque / inertia)
robot_angular_speed_max_radps: 10  # rad/s: robot angular speed limit
robot_restitution: 0.3  # -: share of its closing speed a robot gives back hitting a robot or a wall
kick_spin: 0  # -: spin a kick gives the ball, as a share of the rolling spin at its speed (0: none, negative: back spin)
robot_front_half_angle_rad: 0.4877  # rad: half the angle of the robot's flat hull front seen from its centre; the front stands at radius * cos(angle) from the centre; a dribbler bar nearer the centre (the robot spec's center_to_dribbler) sits in a mouth as wide as the bar
robot_front_contact_margin_m: 0.003  # m: gap up to which the ball counts as touching the dribbler bar (the kicker and dribbler reach it)
robot_front_restitution: 0.35  # -: share of its closing speed the ball keeps bouncing off the front (damped)
dribbler_catch_speed_mps: 1.5  # m/s: a ball touching the front faster than this relative to it bounces instead of being held
dribbler_max_acc_mps2: 6  # m/s^2: a held ball slips away from the dribbler when the robot pulls it harder than this
ball_mass_kg: 0.046  # kg: ball mass (a golf ball)
ball_inertia_factor: 0.4  # -: ball moment of inertia over mass * radius^2 (0.4: a solid sphere)
ball_sliding_friction: 0.35  # -: Coulomb friction coefficient between ball and carpet while the contact point slips
ball_rolling_resistance: 0.035  # -: rolling resistance coefficient: a rolling ball decelerates by this times g
ball_ground_restitution: 0.55  # -: share of its vertical speed a landing ball keeps
ball_min_hop_speed_mps: 0.25  # m/s: a ball bouncing up slower than this stays on the ground
ball_robot_restitution: 0.55  # -: share of its closing speed the ball keeps bouncing off a robot's round body
ball_wall_restitution: 0.5  # -: share of its speed towards a wall the ball keeps after bouncing (also off a goal's posts and outside)
bounce_min_speed_mps: 0.1  # m/s: contacts closing slower than this do not bounce (a body pressed on another rests on it)
goal_restitution: 0.02  # -: share of its speed towards a goal's inside wall the ball keeps (the goal's damping material): a ball shot in stays in
goal_friction: 0.5  # -: share of its speed along a goal's inside wall the ball loses there (0..1)
goal_wall_thickness_m: 0.02  # m: thickness of the goals' back and side walls (and posts)
goal_height_m: 0.155  # m: height of the goals' walls: a ball above it flies over
command_latency_s: 0  # s: robot command latency: a command takes effect this long (simulated time) after it arrived
command_timeout_s: 0.1  # s: a robot told nothing for this long (simulated time) stops, as its firmware would (0: it keeps its last command for ever, as grSim does)
camera_count: 4  # -: cameras (1..8; 4: quadrants in grSim's numbering)
camera_overlap_m: 0.3  # m: width of the band around a split line that both cameras see
camera_height_m: 4  # m: camera height above the field
vision_rate_hz: 60  # Hz: frames per simulated second, each camera
geometry_period_s: 3  # s: simulated time between geometry packets
vision_position_noise_m: 0  # m: standard deviation of Gaussian noise on detected positions (live)
vision_orientation_noise_rad: 0  # rad: standard deviation of Gaussian noise on detected robot headings (live)
vision_latency_s: 0  # s: vision latency: packets leave this long (simulated time) after their capture time; t_sent says so, t_capture stays the capture
vision_missed_detection: 0  # -: probability (0..1) that an object is missing from one camera's frame, drawn per object and camera (live)
vision_missed_ball: 0  # -: probability (0..1) that the ball is missing from one camera's frame, on top of vision_missed_detection
vision_stamp_late_s: 0  # s: t_capture says each frame was captured this much later than it was (a vision that leaves part of its delay out of its stamp)
vision_camera_offset_m: 0  # m: each camera's detections are off by this much, in a direction drawn per camera from the seed
vision_ball_occlusion: false  # -: a ball that a robot's body hides from a camera is not in that camera's frame
vision_false_balls_per_robot_s: 0  # 1/s: false ball detections at the ends of robots' dribbler bars, per robot and simulated second
command_loss: 0  # -: probability (0..1) that a team's RobotControl datagram is lost
reply_loss: 0  # -: probability (0..1) that the answer to one is lost
seed: 1  # -: noise, missed and false detection and loss generator seed (same seed, same frames)
realism: None  # -: realism profile: None or Realistic (deploy/config/realism/<name>.yaml) or a file's path: its noise, delays, losses and false detections go over this file's values, under the flags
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
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
