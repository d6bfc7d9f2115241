// The filters' noise, gates and limits, each declared once. The robots' own limits (speed,
// acceleration, braking, turning) come from the physics file's robot classes (Settings).
#pragma once

namespace tiki::worldmodel {

struct FilterSettings {
  double robot_sigma_pos = 0.003;     // m, vision noise of a robot's position
  double robot_sigma_angle = 0.02;    // rad
  double command_accel_noise = 4.0;   // m/s^2 a robot following our set point does beyond it
  double command_angular_noise = 10;  // rad/s^2
  double command_latency_s = 0.0;     // s from a command's issue to its effect on the robot
  double command_timeout_s = 0.1;     // s: an older command no longer says what the robot does
  double maneuver_nis = 4.0;          // a robot's mean position NIS (2 dof) beyond this: it manoeuvres
                                      // (a bump, an unannounced turn): the set point is not trusted
  double hypothesis_tau_s = 0.1;      // s: a hypothesis' weight (sum of likelihoods) fades so fast
  int max_hypotheses = 3;             // per robot id
  double late_window_s = 0.1;         // s: a frame captured this much before the newest is still fused
  double ball_sigma_pos = 0.003;      // m
  double ball_accel_noise = 1.0;      // m/s^2 beyond the model's deceleration
  double gate_sigma = 5.0;            // innovations beyond this many sigma are outliers ...
  double gate_min = 0.05;             // ... and beyond this many metres
  int outliers_to_reset = 4;          // the ball: this many outliers in a row is a teleport: reset
  double kick_speed_jump = 1.0;       // m/s: a ball this much faster than predicted near a robot is kicked
  double kick_robot_distance = 0.3;   // m from a robot's centre
  double kick_refractory = 0.2;       // s after a kick in which no new kick is seen (a chip rising
                                      // seems to speed up through the camera)
};

}  // namespace tiki::worldmodel
