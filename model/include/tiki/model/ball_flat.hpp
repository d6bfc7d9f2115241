// A ball on the ground along a straight line, in two phases: it slides (deceleration acc_slide)
// until its speed falls to k_switch of the kick speed, then rolls (acc_roll) until it stops.
// Closed forms for distance, speed, the time to travel a distance, and the stop.
#pragma once

#include <cmath>

#include "tiki/model/ball.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::model {

template <class T>
struct FlatBallT {
  Vec2T<T> origin;   // m, where the motion starts (t = 0)
  Vec2T<T> dir;      // unit direction of travel (zero when at rest)
  T v0 = 0;          // m/s, speed at t = 0
  T v_switch = 0;    // m/s, speed at which sliding turns into rolling (<= v0; == v0: rolling)
  T acc_slide = 1;   // m/s^2
  T acc_roll = 1;    // m/s^2
  // Derived once: when and where the phases change and the ball stops.
  T t_switch = 0, s_switch = 0, t_stop = 0, s_stop = 0;

  // A kick: speed (m/s) in direction angle (rad) from origin; it slides first.
  TIKI_HD static FlatBallT kick(const BallParamsT<T>& b, Vec2T<T> origin, T speed, T angle) {
    return from_state(b, origin, Vec2T<T>{std::cos(angle), std::sin(angle)} * speed,
                      b.k_switch * speed);
  }
  // A measured state: position, velocity and the speed at which it will (or did) start rolling;
  // pass switch_speed >= |velocity| for a ball that already rolls.
  TIKI_HD static FlatBallT from_state(const BallParamsT<T>& b, Vec2T<T> pos, Vec2T<T> vel,
                                      T switch_speed) {
    FlatBallT f;
    f.origin = pos;
    f.v0 = vel.norm();
    f.dir = f.v0 > T(0) ? vel / f.v0 : Vec2T<T>{};
    f.v_switch = min_of(max_of(switch_speed, T(0)), f.v0);
    f.acc_slide = b.acc_slide;
    f.acc_roll = b.acc_roll;
    f.t_switch = (f.v0 - f.v_switch) / f.acc_slide;
    f.s_switch = (f.v0 * f.v0 - f.v_switch * f.v_switch) / (T(2) * f.acc_slide);
    f.t_stop = f.t_switch + f.v_switch / f.acc_roll;
    f.s_stop = f.s_switch + f.v_switch * f.v_switch / (T(2) * f.acc_roll);
    return f;
  }

  TIKI_HD bool sliding_at(T t) const { return t < t_switch; }

  // Distance travelled by time t (t < 0 counts as 0; after the stop, the stop distance).
  TIKI_HD T distance(T t) const {
    if (t <= T(0)) return T(0);
    if (t < t_switch) return t * (v0 - T(0.5) * acc_slide * t);
    if (t < t_stop) {
      const T u = t - t_switch;
      return s_switch + u * (v_switch - T(0.5) * acc_roll * u);
    }
    return s_stop;
  }
  TIKI_HD T speed(T t) const {
    if (t <= T(0)) return v0;
    if (t < t_switch) return v0 - acc_slide * t;
    if (t < t_stop) return v_switch - acc_roll * (t - t_switch);
    return T(0);
  }
  TIKI_HD Vec2T<T> position(T t) const { return origin + dir * distance(t); }
  TIKI_HD Vec2T<T> velocity(T t) const { return dir * speed(t); }
  TIKI_HD Vec2T<T> stop_point() const { return origin + dir * s_stop; }

  // When the ball has travelled distance s; never() when it stops short of it.
  TIKI_HD T time_at_distance(T s) const {
    if (s <= T(0)) return T(0);
    if (s > s_stop) return never<T>();
    if (s <= s_switch) {
      // s = v0 t - a t^2 / 2, the earlier root, written without cancellation.
      const T disc = max_of(v0 * v0 - T(2) * acc_slide * s, T(0));
      return T(2) * s / (v0 + std::sqrt(disc));
    }
    const T r = s - s_switch;
    const T disc = max_of(v_switch * v_switch - T(2) * acc_roll * r, T(0));
    const T denom = v_switch + std::sqrt(disc);
    return denom > T(0) ? t_switch + T(2) * r / denom : t_stop;
  }
};

using FlatBall = FlatBallT<double>;
using FlatBallF = FlatBallT<float>;

}  // namespace tiki::model
