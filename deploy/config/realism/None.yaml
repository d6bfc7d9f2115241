# tiki-sim's realism profile None: the field as the simulator knows it. Perfect vision (no noise,
# delay, misses, offsets, occlusion or false balls), every command and answer delivered at once.
# Values for tiki-sim's parameters (tiki-sim --help says what each means); chosen with --realism.
vision_position_noise_m: 0
vision_orientation_noise_rad: 0
vision_latency_s: 0
vision_stamp_late_s: 0
vision_missed_detection: 0
vision_missed_ball: 0
vision_camera_offset_m: 0
vision_ball_occlusion: false
vision_false_balls_per_robot_s: 0
camera_overlap_m: 0.3
command_latency_s: 0
command_loss: 0
reply_loss: 0
