// SBIP, search-based interception prediction: for a ball trajectory (flat or chip) and one robot,
// the earliest time at which the robot can be where the ball is.
//
// f(t) = T_robot(ball(t)) - t; the robot intercepts at the first allowed t with f(t) <= 0. The
// search is a branch and bound over time that cannot skip a window: on [a, b] the ball sweeps the
// segment ball(a)..ball(b), and no robot gets anywhere on it sooner than a lower bound from the
// distance alone (reaction time, then the best straight-line acceleration); an interval whose bound
// exceeds b is dropped, any other is split until it is shorter than eps. Allowed times exclude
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
// reach the nearest point of the reach circle around p.
template <class T>
TIKI_HD T robot_time(const InterceptorT<T>& r, T reach, Vec2T<T> p) {
  const Vec2T<T> d = p - r.pos;
  const T dist = d.norm();
  if (dist <= reach) return T(0);
  return time_to_reach(r.params, r.pos, r.vel, p - d * (reach / dist));
}

// Lower bound of robot_time over the segment p..q.
template <class T>
TIKI_HD T robot_time_bound(const InterceptorT<T>& r, T reach, Vec2T<T> p, Vec2T<T> q) {
  if (distance_to_segment(r.pos, p, q) <= reach) return T(0);
  const Vec2T<T> drift = r.pos + r.vel * r.params.reaction_time;
  const T d = distance_to_segment(drift, p, q) - reach;
  return r.params.reaction_time + min_time_for_distance(r.params, r.vel.norm(), d);
}

// The first t in [lo, hi] with f(t) <= 0 for the ball at ball.position(t); found = false if none.
template <class T, class Ball>
TIKI_HD SbipResultT<T> first_in(const Ball& ball, const InterceptorT<T>& r, T reach, T lo, T hi,
                                T eps) {
  T sa[kStack], sb[kStack];
  int top = 0;
  sa[top] = lo;
  sb[top] = hi;
  ++top;
  while (top > 0) {
    --top;
    const T a = sa[top], b = sb[top];
    const Vec2T<T> pa = ball.position(a), pb = ball.position(b);
    if (robot_time_bound(r, reach, pa, pb) > b) continue;
    if (robot_time(r, reach, pa) <= a) return {true, a, pa};
    if (b - a <= eps || top + 2 > kStack) {
      if (robot_time(r, reach, pb) <= b) return {true, b, pb};
      continue;
    }
    const T m = T(0.5) * (a + b);
    sa[top] = m;  // right half below, left half on top: the earlier one is searched first
    sb[top] = b;
    ++top;
    sa[top] = a;
    sb[top] = m;
    ++top;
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

}  // namespace sbip_detail

template <class T>
TIKI_HD SbipResultT<T> sbip(const FlatBallT<T>& ball, const BallParamsT<T>& bp,
                            const InterceptorT<T>& r, const SbipLimitsT<T>& lim) {
  const auto iv = sbip_detail::allowed_times(ball, ball.s_stop, r, lim);
  return sbip_detail::first_over(ball, r, r.reach(bp), iv, lim.eps);
}

template <class T>
TIKI_HD SbipResultT<T> sbip(const ChipBallT<T>& ball, const BallParamsT<T>& bp,
                            const InterceptorT<T>& r, const SbipLimitsT<T>& lim) {
  auto iv = sbip_detail::allowed_times(ball, ball.s_stop(), r, lim);
  T wa[sbip_detail::kMaxIntervals], wb[sbip_detail::kMaxIntervals];
  const int m = ball.touch_windows(r.params.height, wa, wb, sbip_detail::kMaxIntervals);
  iv.keep(wa, wb, m);
  return sbip_detail::first_over(ball, r, r.reach(bp), iv, lim.eps);
}

// Every window [a, b] in which the robot is early (f <= 0) within the allowed times, up to
// max_windows; returns how many. Starts come from the search above; each end is found by stepping
// (step_s) and bisecting, so a late stretch shorter than step_s inside a window is not reported.
template <class T, class Ball>
TIKI_HD int early_windows(const Ball& ball, const BallParamsT<T>& bp, const InterceptorT<T>& r,
                          const SbipLimitsT<T>& lim, T* wa, T* wb, int max_windows,
                          T step_s = T(0.005)) {
  const T reach = r.reach(bp);
  sbip_detail::Intervals<T> iv;
  if constexpr (requires { ball.touch_windows(T(0), wa, wb, 0); }) {
    iv = sbip_detail::allowed_times(ball, ball.s_stop(), r, lim);
    T ta[sbip_detail::kMaxIntervals], tb[sbip_detail::kMaxIntervals];
    iv.keep(ta, tb, ball.touch_windows(r.params.height, ta, tb, sbip_detail::kMaxIntervals));
  } else {
    iv = sbip_detail::allowed_times(ball, ball.s_stop, r, lim);
  }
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
