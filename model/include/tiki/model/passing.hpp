// Passing power: how hard to kick so that the ball covers a distance in a given time (flat), or
// lands at a distance (chip); clamped to what the kicker and the rules allow, saying when no speed
// can do it.
#pragma once

#include <cmath>

#include "tiki/model/ball_flat.hpp"

namespace tiki::model {

template <class T>
struct KickSpeed {
  T speed = 0;      // m/s, within [min, max]
  bool ok = false;  // false: no allowed speed does what was asked (speed is the nearest limit)
};

// The paper's formula: the ball rolls (deceleration acc_roll) and must cover d in time t:
// v1 = (d + a t^2 / 2) / t, and the kick is v0 = v1 / k_switch (the speed lost while sliding).
template <class T>
TIKI_HD KickSpeed<T> paper_pass_speed(const BallParamsT<T>& b, T d, T t, T min_speed, T max_speed) {
  if (!(t > T(0)) || !(d >= T(0))) return {max_speed, false};
  const T v1 = (d + T(0.5) * b.acc_roll * t * t) / t;
  const T v0 = v1 / b.k_switch;
  if (v0 > max_speed) return {max_speed, false};
  if (v0 < min_speed) return {min_speed, false};
  return {v0, true};
}

// The exact inverse of the two-phase model: the kick speed v0 with FlatBall::kick(v0) at distance
// d exactly at time t, still moving. Sliding all the way: d = v0 t - a_s t^2 / 2. Rolling at t:
// d = s_switch(v0) + k v0 u - a_r u^2 / 2 with u = t - (1 - k) v0 / a_s, a quadratic in v0.
template <class T>
TIKI_HD KickSpeed<T> pass_speed(const BallParamsT<T>& b, T d, T t, T min_speed, T max_speed) {
  if (!(t > T(0)) || !(d >= T(0))) return {max_speed, false};
  const T k = b.k_switch, as = b.acc_slide, ar = b.acc_roll;
  T v0 = (d + T(0.5) * as * t * t) / t;  // sliding the whole time
  if (t > (T(1) - k) * v0 / as) {
    // Rolling at t: A v0^2 + B v0 + C = d.
    const T c = (T(1) - k) / as;
    const T A = (T(1) - k * k) / (T(2) * as) - k * c - T(0.5) * ar * c * c;
    const T B = k * t + ar * c * t;
    const T C = -T(0.5) * ar * t * t - d;
    if (std::fabs(A) < T(1e-12)) {
      v0 = -C / B;
    } else {
      const T disc = B * B - T(4) * A * C;
      if (disc < T(0)) return {max_speed, false};
      // The root on the increasing branch (distance grows with v0 there).
      v0 = (-B + std::sqrt(disc)) / (T(2) * A);
      if (A > T(0) && v0 < T(0)) v0 = (-B - std::sqrt(disc)) / (T(2) * A);
    }
  }
  // It must still be moving at t (not stopped short and waiting there).
  const FlatBallT<T> f = FlatBallT<T>::from_state(b, {}, {v0, T(0)}, k * v0);
  if (!(v0 > T(0)) || f.t_stop < t) {
    // Even the slowest speed that still gets there arrives too early: the ball would stop first.
    return {min_of(max_of(v0, min_speed), max_speed), false};
  }
  if (v0 > max_speed) return {max_speed, false};
  if (v0 < min_speed) return {min_speed, false};
  return {v0, true};
}

// A chip that lands (first touch down) at distance d, kicked at elevation (rad):
// d = v^2 sin(2 elevation) / g.
template <class T>
TIKI_HD KickSpeed<T> chip_speed(const BallParamsT<T>& b, T d, T elevation, T min_speed,
                                T max_speed) {
  const T s2 = std::sin(T(2) * elevation);
  if (!(d >= T(0)) || !(s2 > T(0))) return {max_speed, false};
  const T v = std::sqrt(d * b.gravity / s2);
  if (v > max_speed) return {max_speed, false};
  if (v < min_speed) return {min_speed, false};
  return {v, true};
}

}  // namespace tiki::model
