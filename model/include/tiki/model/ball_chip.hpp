// A chipped ball: it flies under gravity, lands and hops (each landing keeps a fraction of the
// horizontal and vertical speed), and once a hop would be lower than chip_min_hop_height it rolls
// like a flat ball (rolling phase only). All along one straight line in xy.
#pragma once

#include <cmath>

#include "tiki/model/ball_flat.hpp"

namespace tiki::model {

template <class T>
struct ChipBallT {
  static constexpr int kMaxHops = 8;  // the first flight included

  struct Hop {
    T t0, s0;   // start time (s) and distance (m)
    T vxy, vz;  // speeds in the hop (m/s)
    T duration;
  };
  Vec2T<T> origin;
  Vec2T<T> dir;
  T gravity = T(9.81);
  int hops = 0;
  Hop hop[kMaxHops]{};
  FlatBallT<T> roll;   // after the last hop, starting at t_roll
  T t_roll = 0, s_roll = 0;

  // A chip kick: speed (m/s) at elevation (rad) above the ground, in direction angle (rad).
  TIKI_HD static ChipBallT kick(const BallParamsT<T>& b, Vec2T<T> origin, T speed, T elevation,
                                T angle) {
    ChipBallT c;
    c.origin = origin;
    c.dir = {std::cos(angle), std::sin(angle)};
    c.gravity = b.gravity;
    T vxy = speed * std::cos(elevation), vz = speed * std::sin(elevation);
    T t = 0, s = 0;
    while (c.hops < kMaxHops && vz > T(0) &&
           (c.hops == 0 || vz * vz >= T(2) * b.gravity * b.chip_min_hop_height)) {
      const T d = T(2) * vz / b.gravity;
      c.hop[c.hops++] = {t, s, vxy, vz, d};
      t += d;
      s += vxy * d;
      vxy *= c.hops == 1 ? b.chip_damping_xy_first : b.chip_damping_xy_others;
      vz *= b.chip_damping_z;
    }
    c.t_roll = t;
    c.s_roll = s;
    c.roll = FlatBallT<T>::from_state(b, origin + c.dir * s, c.dir * vxy, vxy);
    return c;
  }

  // Where the first flight lands (distance from the kick, m) and when (s).
  TIKI_HD T first_landing_distance() const { return hops > 0 ? hop[0].vxy * hop[0].duration : T(0); }
  TIKI_HD T first_landing_time() const { return hops > 0 ? hop[0].duration : T(0); }

  TIKI_HD T distance(T t) const {
    if (t <= T(0)) return T(0);
    if (t >= t_roll) return s_roll + roll.distance(t - t_roll);
    for (int i = 0; i < hops; ++i) {
      const Hop& h = hop[i];
      if (t < h.t0 + h.duration) return h.s0 + h.vxy * (t - h.t0);
    }
    return s_roll;
  }
  // Height of the ball's lowest point above the ground (m).
  TIKI_HD T height(T t) const {
    if (t <= T(0) || t >= t_roll) return T(0);
    for (int i = 0; i < hops; ++i) {
      const Hop& h = hop[i];
      if (t < h.t0 + h.duration) {
        const T u = t - h.t0;
        return max_of(u * (h.vz - T(0.5) * gravity * u), T(0));
      }
    }
    return T(0);
  }
  TIKI_HD T speed_xy(T t) const {
    if (t >= t_roll) return roll.speed(t - t_roll);
    for (int i = 0; i < hops; ++i) {
      if (t < hop[i].t0 + hop[i].duration) return hop[i].vxy;
    }
    return roll.v0;
  }
  TIKI_HD Vec2T<T> position(T t) const { return origin + dir * distance(t); }
  TIKI_HD Vec2T<T> velocity(T t) const { return dir * speed_xy(t); }
  TIKI_HD T t_stop() const { return t_roll + roll.t_stop; }
  TIKI_HD T s_stop() const { return s_roll + roll.s_stop; }
  TIKI_HD Vec2T<T> stop_point() const { return origin + dir * s_stop(); }

  // When the ball has travelled distance s in xy; never() when it stops short.
  TIKI_HD T time_at_distance(T s) const {
    if (s <= T(0)) return T(0);
    if (s >= s_roll) {
      const T r = roll.time_at_distance(s - s_roll);
      return r >= never<T>() ? r : t_roll + r;
    }
    for (int i = 0; i < hops; ++i) {
      const Hop& h = hop[i];
      if (s < h.s0 + h.vxy * h.duration) return h.t0 + (s - h.s0) / h.vxy;
    }
    return t_roll;
  }

  // The time windows [a, b] in which the ball is low enough for a robot of this height to touch:
  // writes at most max_windows of them, returns how many. The last one is open-ended (b = never).
  TIKI_HD int touch_windows(T robot_height, T* a, T* b, int max_windows) const {
    int n = 0;
    T open_from = 0;  // start of the current low stretch
    for (int i = 0; i < hops && n < max_windows; ++i) {
      const Hop& h = hop[i];
      const T disc = h.vz * h.vz - T(2) * gravity * robot_height;
      if (disc <= T(0)) continue;  // this hop never rises above the robot
      const T root = std::sqrt(disc);
      const T up = h.t0 + (h.vz - root) / gravity, down = h.t0 + (h.vz + root) / gravity;
      if (up > open_from) {
        a[n] = open_from;
        b[n] = up;
        ++n;
      }
      open_from = down;
    }
    if (n < max_windows) {
      a[n] = open_from;
      b[n] = never<T>();
      ++n;
    }
    return n;
  }
};

using ChipBall = ChipBallT<double>;
using ChipBallF = ChipBallT<float>;

}  // namespace tiki::model
