// SBIP, search-based interception prediction: for a ball trajectory (flat or chip) and one robot,
// the earliest time at which the robot can be where the ball is.
//
// f(t) = T_robot(ball(t)) - t; the robot intercepts at the first allowed t with f(t) <= 0. The
// search is a branch and bound over time that cannot skip a window: on [a, b] the ball sweeps the
// segment ball(a)..ball(b); an interval is dropped when bounds prove the robot late everywhere on
// it (first_in), any other is split until it is shorter than eps. Allowed times exclude
// what the rules or the ball forbid: after the ball leaves the field, ball positions in a defense
// area (for all but the keeper), a chip flying above the robot, before t_min.
#pragma once

#include <cmath>

#include "tiki/model/ball_chip.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/robot_motion.hpp"

namespace tiki::model {

template <class T>
struct InterceptorT {
  RobotParamsT<T> params;
  Vec2T<T> pos;
  Vec2T<T> vel;
  bool keeper = false;     // may enter the defense areas
  bool dribbler = false;   // receives with the dribbler: reach grows by params.dribbler_reach
  TIKI_HD T reach(const BallParamsT<T>& b) const {
    return params.radius + b.radius + (dribbler ? params.dribbler_reach : T(0));
  }
};

using Interceptor = InterceptorT<double>;

template <class T>
struct SbipLimitsT {
  FieldT<T> field;
  bool respect_field = true;   // no interception once the ball has left the field
  bool respect_defense = true; // only the keeper may intercept inside a defense area
  T t_min = T(0);              // s, nothing before this
  T t_max = T(10);             // s, the horizon
  T eps = T(5e-5);             // s, resolution of the search (windows shorter than this may be missed)
};

template <class T>
struct SbipResultT {
  bool found = false;
  T t = never<T>();     // s after the ball's t = 0
  Vec2T<T> point{};     // where the ball is then
};

namespace sbip_detail {

constexpr int kMaxIntervals = 16;
constexpr int kStack = 64;

template <class T>
struct Intervals {
  T a[kMaxIntervals];
  T b[kMaxIntervals];
  int n = 0;
  TIKI_HD void add(T lo, T hi) {
    if (hi > lo && n < kMaxIntervals) {
      a[n] = lo;
      b[n] = hi;
      ++n;
    }
  }
  // Removes (lo, hi) from every interval.
  TIKI_HD void cut(T lo, T hi) {
    Intervals out;
    for (int i = 0; i < n; ++i) {
      if (hi <= a[i] || lo >= b[i]) {
        out.add(a[i], b[i]);
      } else {
        out.add(a[i], lo);
        out.add(hi, b[i]);
      }
    }
    *this = out;
  }
  // Keeps only the parts inside one of [wa[k], wb[k]].
  TIKI_HD void keep(const T* wa, const T* wb, int m) {
    Intervals out;
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < m; ++k) out.add(max_of(a[i], wa[k]), min_of(b[i], wb[k]));
    }
    *this = out;
  }
};

// The least time any robot of these limits needs to cover distance d starting at speed s0 in the
// best direction (accelerate straight to max_speed): a lower bound of every real motion.
template <class T>
TIKI_HD T min_time_for_distance(const RobotParamsT<T>& r, T s0, T d) {
  if (d <= T(0)) return T(0);
  if (s0 >= r.max_speed) return d / s0;
  const T d_acc = (r.max_speed * r.max_speed - s0 * s0) / (T(2) * r.max_accel);
  if (d <= d_acc) return T(2) * d / (s0 + std::sqrt(s0 * s0 + T(2) * r.max_accel * d));
  return (r.max_speed - s0) / r.max_accel + (d - d_acc) / r.max_speed;
}

// The robot's time to touch a ball at p: at once when already within reach, else the time to
// reach the nearest point of the reach circle around p. RobotTimeT keeps what does not depend on p
// (for callers that ask one robot about many points); robot_time makes it for one question.
template <class T>
struct RobotTimeT {
  motion_detail::LimitsT<T> l;
  T reaction_time, reach;
  Vec2T<T> pos, vel, drift;
  TIKI_HD RobotTimeT(const InterceptorT<T>& r, T reach_)
      : l(r.params), reaction_time(r.params.reaction_time), reach(reach_), pos(r.pos), vel(r.vel),
        drift(r.pos + r.vel * r.params.reaction_time) {}
  TIKI_HD T operator()(Vec2T<T> p) const { return at<false>(p); }
  // WithinLimit: as time_to_reach's, for a robot no faster than its limit.
  template <bool WithinLimit>
  TIKI_HD T at(Vec2T<T> p) const {
    const Vec2T<T> d = p - pos;
    const T dist = d.norm();
    const T t = time_to_reach<WithinLimit>(l, reaction_time, drift, vel, p - d * (reach / dist));
    return dist <= reach ? T(0) : t;  // (a select: see run_time)
  }
};

template <class T>
TIKI_HD T robot_time(const InterceptorT<T>& r, T reach, Vec2T<T> p) {
  return RobotTimeT<T>(r, reach)(p);
}

// The farthest any robot of these limits gets in time t from speed s0 (the inverse of
// min_time_for_distance; below zero for t < 0): comparing distances needs no square root.
template <class T>
TIKI_HD T max_distance_in(const RobotParamsT<T>& r, T s0, T t) {
  if (t < T(0)) return -never<T>();
  if (s0 >= r.max_speed) return s0 * t;
  const T t_acc = (r.max_speed - s0) / r.max_accel;
  if (t <= t_acc) return t * (s0 + T(0.5) * r.max_accel * t);
  return T(0.5) * (s0 + r.max_speed) * t_acc + r.max_speed * (t - t_acc);
}

// An upper bound of |grad robot_time| over points at least dist_min from the robot's drift point
// (robot_motion.hpp derives it for time_to_reach; shifting the target by the reach contracts).
template <class T>
TIKI_HD T robot_time_slope_k(const RobotParamsT<T>& r, T speed0) {
  const T a = r.max_accel, b = r.max_brake;
  return max_of(max_of(T(1) / a, T(1) / b + T(1) / std::sqrt(a * b)), (T(1) + speed0 / r.max_speed) / b);
}
// k: robot_time_slope_k(r, speed0), for callers that bound many segments of one robot.
template <class T>
TIKI_HD T robot_time_slope(const RobotParamsT<T>& r, T speed0, T dist_min, T k) {
  return max_of(T(1) / r.max_speed, T(1) / std::sqrt(T(2) * r.max_accel * dist_min)) + k * speed0 / dist_min;
}
template <class T>
TIKI_HD T robot_time_slope(const RobotParamsT<T>& r, T speed0, T dist_min) {
  return robot_time_slope(r, speed0, dist_min, robot_time_slope_k(r, speed0));
}

// The first t in [lo, hi] with robot_time(ball(t)) <= t; found = false if none. An interval
// [a, b] is dropped when no time in it can work, by either bound:
//  - distance: no robot gets onto the segment ball(a)..ball(b) by b (max_distance_in);
//  - slope: robot_time changes by at most L per metre of the segment, so between the values at
//    the ends it stays above (g(a) + g(b) - L (s(b) - s(a))) / 2 (only where robot_time is
//    continuous: the segment keeps out of the reach circle and off the drift point).
template <class T, class Ball>
TIKI_HD SbipResultT<T> first_in(const Ball& ball, const InterceptorT<T>& r, T reach, T lo, T hi,
                                T eps) {
  struct Span {
    T a, b, ga, gb;
    Vec2T<T> pa, pb;  // the ball then (each computed once)
  };
  Span st[kStack];
  int top = 0;
  const T speed0 = r.vel.norm(), k_slope = robot_time_slope_k(r.params, speed0);
  const RobotTimeT<T> g(r, reach);
  const Vec2T<T> drift = g.drift;
  const Vec2T<T> p_lo = ball.position(lo), p_hi = ball.position(hi);
  st[top++] = {lo, hi, g(p_lo), g(p_hi), p_lo, p_hi};
  while (top > 0) {
    const Span sp = st[--top];
    if (sp.ga <= sp.a) return {true, sp.a, sp.pa};
    const T near_robot = distance_to_segment(r.pos, sp.pa, sp.pb);
    if (near_robot > reach) {
      const T d = distance_to_segment(drift, sp.pa, sp.pb) - reach;
      if (d > max_distance_in(r.params, speed0, sp.b - r.params.reaction_time)) continue;
      if (d > T(0)) {
        const T len = (sp.pb - sp.pa).norm();
        const T slope = robot_time_slope(r.params, speed0, d, k_slope);
        if (T(0.5) * (sp.ga + sp.gb - slope * len) > sp.b) continue;
      }
    }
    if (sp.b - sp.a <= eps || top + 2 > kStack) {
      if (sp.gb <= sp.b) return {true, sp.b, sp.pb};
      continue;
    }
    const T m = T(0.5) * (sp.a + sp.b);
    const Vec2T<T> pm = ball.position(m);
    const T gm = g(pm);
    st[top++] = {m, sp.b, gm, sp.gb, pm, sp.pb};  // the later half below, the earlier one searched first
    st[top++] = {sp.a, m, sp.ga, gm, sp.pa, pm};
  }
  return {};
}

// The times the ball may be intercepted at, before the chip's height windows.
template <class T, class Ball>
TIKI_HD Intervals<T> allowed_times(const Ball& ball, T s_stop, const InterceptorT<T>& r,
                                   const SbipLimitsT<T>& lim) {
  Intervals<T> iv;
  T end = lim.t_max;
  T s_end = s_stop;
  if (lim.respect_field) {
    // A ball kicked from outside the field leaves at once (s_out = 0).
    const T s_out = lim.field.exit_distance(ball.origin, ball.dir, s_stop + T(1));
    if (s_out < s_stop) {
      s_end = s_out;
      end = min_of(end, ball.time_at_distance(s_out));
    }
  }
  iv.add(lim.t_min, end);
  if (lim.respect_defense && !r.keeper) {
    T s0 = 0, s1 = 0;
    for (int k = 0; k < 2; ++k) {
      const RectT<T> area = k == 0 ? lim.field.our_defense_area() : lim.field.their_defense_area();
      if (area.clip(ball.origin, ball.dir, s_end, s0, s1)) {
        const T ta = ball.time_at_distance(s0);
        const T tb = s1 >= s_stop ? never<T>() : ball.time_at_distance(s1);
        iv.cut(ta, tb);
      }
    }
  }
  return iv;
}

template <class T, class Ball>
TIKI_HD SbipResultT<T> first_over(const Ball& ball, const InterceptorT<T>& r, T reach,
                                  const Intervals<T>& iv, T eps) {
  for (int i = 0; i < iv.n; ++i) {
    const SbipResultT<T> res = first_in(ball, r, reach, iv.a[i], iv.b[i], eps);
    if (res.found) return res;
  }
  return {};
}

// Every allowed time: the flat ball's, and the chip's limited to its touch windows.
template <class T>
TIKI_HD Intervals<T> allowed(const FlatBallT<T>& ball, const InterceptorT<T>& r,
                             const SbipLimitsT<T>& lim) {
  return allowed_times(ball, ball.s_stop, r, lim);
}
template <class T>
TIKI_HD Intervals<T> allowed(const ChipBallT<T>& ball, const InterceptorT<T>& r,
                             const SbipLimitsT<T>& lim) {
  Intervals<T> iv = allowed_times(ball, ball.s_stop(), r, lim);
  T wa[kMaxIntervals], wb[kMaxIntervals];
  iv.keep(wa, wb, ball.touch_windows(r.params.height, wa, wb, kMaxIntervals));
  return iv;
}

}  // namespace sbip_detail

// Ball: FlatBallT<T> or ChipBallT<T>.
template <class T, class Ball>
TIKI_HD SbipResultT<T> sbip(const Ball& ball, const BallParamsT<T>& bp, const InterceptorT<T>& r,
                            const SbipLimitsT<T>& lim) {
  return sbip_detail::first_over(ball, r, r.reach(bp), sbip_detail::allowed(ball, r, lim), lim.eps);
}

// Every window [a, b] in which the robot is early (f <= 0) within the allowed times, up to
// max_windows; returns how many. Starts come from the search above; each end is found by stepping
// (step_s) and bisecting, so a late stretch shorter than step_s inside a window is not reported.
template <class T, class Ball>
TIKI_HD int early_windows(const Ball& ball, const BallParamsT<T>& bp, const InterceptorT<T>& r,
                          const SbipLimitsT<T>& lim, T* wa, T* wb, int max_windows,
                          T step_s = T(0.005)) {
  const T reach = r.reach(bp);
  const sbip_detail::Intervals<T> iv = sbip_detail::allowed(ball, r, lim);
  int n = 0;
  for (int i = 0; i < iv.n && n < max_windows; ++i) {
    T from = iv.a[i];
    while (n < max_windows && from < iv.b[i]) {
      const auto start = sbip_detail::first_in(ball, r, reach, from, iv.b[i], lim.eps);
      if (!start.found) break;
      // Step until the robot is late again, then bisect the step.
      T lo = start.t, hi = start.t;
      bool late = false;
      while (hi < iv.b[i]) {
        const T next = min_of(hi + step_s, iv.b[i]);
        if (sbip_detail::robot_time(r, reach, ball.position(next)) > next) {
          late = true;
          lo = hi;
          hi = next;
          break;
        }
        hi = next;
      }
      if (late) {
        while (hi - lo > lim.eps) {
          const T m = T(0.5) * (lo + hi);
          if (sbip_detail::robot_time(r, reach, ball.position(m)) <= m) lo = m;
          else hi = m;
        }
      }
      wa[n] = start.t;
      wb[n] = late ? lo : iv.b[i];
      ++n;
      from = late ? hi : iv.b[i];
    }
  }
  return n;
}

}  // namespace tiki::model
