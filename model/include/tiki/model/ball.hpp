// The ball's physical parameters: one struct, shared by every CPU and GPU model of the ball.
// Decelerations are positive magnitudes (the vision's ball models send them negative).
#pragma once

#include "tiki/model/hd.hpp"
#include "tiki/model/rules.hpp"

namespace tiki::model {

template <class T>
struct BallParamsT {
  T radius = T(0.0215);        // m
  T acc_slide = T(3.0);        // m/s^2, deceleration while the ball slides after a flat kick
  T acc_roll = T(0.3);         // m/s^2, deceleration while it rolls
  T k_switch = T(5.0 / 7.0);   // sliding turns into rolling at this fraction of the kick speed
  T max_speed = T(rules::kMaxBallSpeed);  // m/s, the rule's limit (kicker limits may be lower)
  T gravity = T(9.81);         // m/s^2
  T chip_damping_xy_first = T(0.75);   // horizontal speed kept at the first landing of a chip
  T chip_damping_xy_others = T(0.95);  // ... at every later landing
  T chip_damping_z = T(0.5);           // vertical speed kept at each landing
  T chip_min_hop_height = T(0.01);     // m: a hop lower than this is rolling

  template <class U>
  TIKI_HD BallParamsT<U> as() const {
    return {U(radius),        U(acc_slide), U(acc_roll), U(k_switch), U(max_speed), U(gravity),
            U(chip_damping_xy_first), U(chip_damping_xy_others), U(chip_damping_z),
            U(chip_min_hop_height)};
  }
};

using BallParams = BallParamsT<double>;
using BallParamsF = BallParamsT<float>;

}  // namespace tiki::model
