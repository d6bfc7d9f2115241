// A robot class's physical parameters (ours, theirs): one struct, shared by every CPU and GPU
// model of robot motion and interception. All limits are positive magnitudes.
#pragma once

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

  template <class U>
  TIKI_HD RobotParamsT<U> as() const {
    return {U(radius),    U(height),        U(max_speed),      U(max_accel),
            U(max_brake), U(reaction_time), U(dribbler_reach), U(chip_elevation),
            U(max_angular_accel)};
  }
};

using RobotParams = RobotParamsT<double>;
using RobotParamsF = RobotParamsT<float>;

}  // namespace tiki::model
