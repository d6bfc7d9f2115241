// A robot class's physical parameters (ours, theirs): one struct, shared by every CPU and GPU
// model of robot motion and interception, by the skills (where the ball sits when held, where the
// kicker fires), the world model, tiki-sim (its body and dribbler bar) and what is sent to a
// simulator that accepts robot specs. All limits are positive magnitudes.
#pragma once

#include <cmath>

#include "tiki/model/hd.hpp"

namespace tiki::model {

// Robot ids per team are 0..kMaxRobotsPerTeam-1 (the league's); the searches are sized for them.
inline constexpr int kMaxRobotsPerTeam = 16;

template <class T>
struct RobotParamsT {
  T radius = T(0.09);          // m
  T height = T(0.15);          // m
  T max_speed = T(3.0);        // m/s
  T max_accel = T(3.0);        // m/s^2 (speeding up)
  T max_brake = T(5.0);        // m/s^2 (slowing down)
  T reaction_time = T(0.1);    // s before a robot of this class reacts to anything
  T dribbler_reach = T(0.0);   // m added to the reach when it receives with the dribbler
  T chip_elevation = T(0.78539816339744831);  // rad above the ground: its kicker's chip (45 deg)
  T max_angular_accel = T(30.0);  // rad/s^2
  // m from the robot's centre to its dribbler bar, where the ball touches it and the kicker fires
  // (the ball's centre a ball radius farther). The bar may sit in a mouth behind the hull's front:
  // the ER-Force simulator's robot has it at 0.0645 (the ball's centre 0.086 m out), 1.5 cm behind
  // its front at 0.0795; the default is a bar at that front.
  T center_to_dribbler = T(0.0795);
  T dribbler_width = T(0.07);  // m: the bar's width, where the ball is held and kicked
  T kick_flat_max = T(6.5);    // m/s: the flat kicker's top ball speed (standing robot)
  T kick_chip_max = T(6.5);    // m/s: the chip kicker's top ball speed (standing robot)

  // m from the centre to the held ball's centre (touching the bar).
  TIKI_HD T ball_at_dribbler(T ball_radius) const { return center_to_dribbler + ball_radius; }

  template <class U>
  TIKI_HD RobotParamsT<U> as() const {
    return {U(radius),         U(height),         U(max_speed),          U(max_accel),
            U(max_brake),      U(reaction_time),  U(dribbler_reach),     U(chip_elevation),
            U(max_angular_accel), U(center_to_dribbler), U(dribbler_width), U(kick_flat_max),
            U(kick_chip_max)};
  }
};

using RobotParams = RobotParamsT<double>;
using RobotParamsF = RobotParamsT<float>;

// m: the widest bar a round body of the spec's radius holds at its center_to_dribbler (0 when
// the bar lies outside the body).
inline double widest_dribbler(const RobotParams& r) {
  return r.center_to_dribbler <= r.radius
             ? 2 * std::sqrt(r.radius * r.radius - r.center_to_dribbler * r.center_to_dribbler)
             : 0.0;
}

}  // namespace tiki::model
