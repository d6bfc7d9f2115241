# tiki-sim's realism profile Realistic: what the ER-Force simulator's Realistic profile
# (config/simulator-realism/Realistic.txt) does to the field, as tiki-sim models it. Values for
# tiki-sim's parameters (tiki-sim --help says what each means); chosen with --realism.
vision_position_noise_m: 0.0014        # ball 1.4 mm, robots 1.3 mm there
vision_orientation_noise_rad: 0.01
vision_latency_s: 0.035                # frames leave 35 ms after their capture ...
vision_stamp_late_s: 0.025             # ... while t_capture claims 10 ms of processing
vision_missed_detection: 0.02          # robots 2%
vision_missed_ball: 0.03               # the ball 5% in all
vision_camera_offset_m: 0.02           # two cameras up to 4 cm apart
vision_ball_occlusion: true
vision_false_balls_per_robot_s: 0.05   # at the dribbler bars' ends
camera_overlap_m: 1.0
command_latency_s: 0.003
command_loss: 0.03
reply_loss: 0.1
