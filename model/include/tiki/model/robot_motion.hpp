// Time-optimal robot motion under a speed limit and separate limits for speeding up and slowing
// down: 1-D bang-bang profiles, 2-D trajectories from two synchronised axes (ending at rest), and
// closed-form arrival times for interception.
//
// Conventions: SI units; limits positive; t = 0 is "now". Trajectory1D/2D start acting at once;
// time_to_reach and time_to_stop_at add the robot class's reaction time, during which the robot
// keeps its velocity.
#pragma once

#include <cmath>

#include "tiki/model/hd.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::model {

namespace motion_detail {

// A robot's speed limit, accelerations and their reciprocals: the closed forms below multiply by
// them, so that their divisions are made once, apart from the data (none waits for another).
template <class T>
struct LimitsT {
  T vmax, a, b, inv_v, inv_a, inv_b;
  TIKI_HD LimitsT(T vmax_, T a_, T b_)
      : vmax(vmax_), a(a_), b(b_), inv_v(T(1) / vmax_), inv_a(T(1) / a_), inv_b(T(1) / b_) {}
  TIKI_HD explicit LimitsT(const RobotParamsT<T>& r) : LimitsT(r.max_speed, r.max_accel, r.max_brake) {}
};

// Time to cover d >= 0 from speed u in [0, vmax] (towards the goal), accelerating at a up to vmax,
// passing the goal at speed. 2d / (u + sqrt(u^2 + 2ad)) is (sqrt(u^2 + 2ad) - u) / a without the
// cancellation when u^2 >> 2ad. Here and below the guards are selects at the end, not early
// returns: a vectorised loop over targets (the CPU backend's tables) then needs no nested masks.
template <class T>
TIKI_HD inline T run_time(T d, T u, const LimitsT<T>& l) {
  const T d_acc = (l.vmax * l.vmax - u * u) * (T(0.5) * l.inv_a);
  const T t = d <= d_acc ? T(2) * d / (u + std::sqrt(u * u + T(2) * l.a * d))
                         : (l.vmax - u) * l.inv_a + (d - d_acc) * l.inv_v;
  return d <= T(0) ? T(0) : t;
}

// run_time(d, 0, l): from rest the first case is sqrt(2 d / a).
template <class T>
TIKI_HD inline T run_time_from_rest(T d, const LimitsT<T>& l) {
  const T d_acc = l.vmax * l.vmax * (T(0.5) * l.inv_a);
  const T t = d <= d_acc ? std::sqrt(T(2) * d * l.inv_a) : l.vmax * l.inv_a + (d - d_acc) * l.inv_v;
  return d <= T(0) ? T(0) : t;
}

// 1-D pass-through for u <= vmax (a larger u, from rounding, counts as vmax): time to cover
// d >= 0 from speed u along the line. Moving away (u < 0) is braked to rest first, then run from
// rest over the longer distance: the inputs are chosen first and one run_time follows, so that
// a loop over targets computes one square root, not one per case (the CPU's tables vectorise it).
template <class T>
TIKI_HD inline T pass_time_within_limit(T d, T u, const LimitsT<T>& l) {
  const bool away = u < T(0);
  const T brake = away ? -u * l.inv_b : T(0);
  return brake + run_time(away ? d + u * u * (T(0.5) * l.inv_b) : d, away ? T(0) : min_of(u, l.vmax), l);
}

// 1-D pass-through: time to cover d >= 0 from speed u along the line (any sign). Moving away
// (u < 0) is braked to rest first; a speed above vmax is braked at b down to vmax (the goal may
// be passed while braking).
template <class T>
TIKI_HD inline T pass_time(T d, T u, const LimitsT<T>& l) {
  if (u > l.vmax) {
    const T d_brake = (u * u - l.vmax * l.vmax) * (T(0.5) * l.inv_b);
    if (d <= d_brake) return T(2) * d / (u + std::sqrt(u * u - T(2) * l.b * d));
    return (u - l.vmax) * l.inv_b + (d - d_brake) * l.inv_v;
  }
  return pass_time_within_limit(d, u, l);
}

// The phases (duration, acceleration) of the time-optimal 1-D profile from offset d to the goal
// (d = goal - start) at velocity u, ending at rest on the goal, handed to out(dt, acc) in order.
// Cases: moving away: brake to rest, then go; unable to stop before the goal (u^2 > 2 b d):
// brake to rest beyond it, then come back; faster than vmax: brake to vmax; then accelerate at a
// to the peak speed (or vmax and cruise) and brake at b onto the goal. At most 4 phases.
template <class T, class Out>
TIKI_HD void plan_stop(T d, T u, T vmax, T a, T b, Out& out) {
  if (d == T(0) && u == T(0)) return;
  T s = T(1);  // the profile is planned for a goal ahead (d >= 0) and mirrored by s
  if (d < T(0)) {
    d = -d;
    u = -u;
    s = T(-1);
  }
  if (u < T(0)) {
    out(-u / b, s * b);
    d += u * u / (T(2) * b);
    u = T(0);
  } else if (u * u > T(2) * b * d) {
    out(u / b, -s * b);
    d = u * u / (T(2) * b) - d;
    u = T(0);
    s = -s;
  } else if (u > vmax) {
    out((u - vmax) / b, -s * b);
    d = max_of(d - (u * u - vmax * vmax) / (T(2) * b), T(0));
    u = vmax;
  }
  // Here 0 <= u <= vmax and the goal is at least the braking distance u^2 / 2b ahead.
  T vp = std::sqrt((T(2) * a * b * d + b * u * u) / (a + b));
  if (vp < u) vp = u;  // rounding when the goal is exactly at the braking distance
  if (vp < vmax) {
    out((vp - u) / a, s * a);
    out(vp / b, -s * b);
  } else {
    out((vmax - u) / a, s * a);
    const T cruise = d - (vmax * vmax - u * u) / (T(2) * a) - vmax * vmax / (T(2) * b);
    out(max_of(cruise / vmax, T(0)), T(0));
    out(vmax / b, -s * b);
  }
}

template <class T>
struct DurationSum {
  T t = T(0);
  TIKI_HD void operator()(T dt, T) {
    if (dt > T(0)) t += dt;
  }
};

// Duration of the profile plan_stop describes, without storing it.
template <class T>
TIKI_HD T stop_time(T d, T u, T vmax, T a, T b) {
  DurationSum<T> sum;
  plan_stop(d, u, vmax, a, b, sum);
  return sum.t;
}

}  // namespace motion_detail

// 1-D time-optimal bang-bang profile ending at rest on the target: accelerate at max_accel,
// cruise at vmax, brake at max_brake; an initial speed above vmax or towards the wrong side is
// braked first, one that cannot stop in time overshoots and comes back. Before t = 0 it holds the
// start, after duration() the target.
template <class T>
struct Trajectory1D {
  static constexpr int kMaxPhases = 4;
  T x0{}, v0{}, target{};
  T t_start[kMaxPhases + 1]{};  // phase i runs over [t_start[i], t_start[i + 1])
  T x[kMaxPhases]{}, v[kMaxPhases]{}, acc[kMaxPhases]{};
  int n = 0;

  TIKI_HD static Trajectory1D make(T x0, T v0, T target, T vmax, T accel, T brake) {
    Trajectory1D tr;
    tr.x0 = x0;
    tr.v0 = v0;
    tr.target = target;
    Builder b{&tr, x0, v0};
    motion_detail::plan_stop(target - x0, v0, vmax, accel, brake, b);
    return tr;
  }

  TIKI_HD T duration() const { return t_start[n]; }
  TIKI_HD T position(T t) const {
    if (t <= T(0)) return x0;
    if (t >= duration()) return target;
    const int i = phase(t);
    const T u = t - t_start[i];
    return x[i] + u * (v[i] + T(0.5) * acc[i] * u);
  }
  TIKI_HD T velocity(T t) const {
    if (t <= T(0)) return v0;
    if (t >= duration()) return T(0);
    const int i = phase(t);
    return v[i] + acc[i] * (t - t_start[i]);
  }
  TIKI_HD T acceleration(T t) const {
    if (t < T(0) || t >= duration()) return T(0);
    return acc[phase(t)];
  }
  // Velocity when phase i begins (i <= n; i == n: at the end, at rest).
  TIKI_HD T velocity_at_phase(int i) const { return i < n ? v[i] : T(0); }

 private:
  TIKI_HD int phase(T t) const {
    int i = 0;
    while (i + 1 < n && t >= t_start[i + 1]) ++i;
    return i;
  }
  struct Builder {
    Trajectory1D* tr;
    T x, v;
    TIKI_HD void operator()(T dt, T a) {
      if (!(dt > T(0)) || tr->n >= kMaxPhases) return;
      const int i = tr->n++;
      tr->x[i] = x;
      tr->v[i] = v;
      tr->acc[i] = a;
      tr->t_start[i + 1] = tr->t_start[i] + dt;
      x += dt * (v + T(0.5) * a * dt);
      v += a * dt;
    }
  };
};

// 2-D trajectory from position and velocity to a target, ending at rest: each axis is a
// Trajectory1D with the limits scaled by its share of a unit vector (cos, sin), so the speed and
// acceleration vectors stay within the limits; the share is searched (bracketed, like Sumatra's
// BangBangTrajectory2D bisection, parametrised without trigonometry) so that both axes arrive
// together. A share under which one axis starts faster than its part of max_speed would let the
// other axis speed up while it still brakes slowly, exceeding max_speed in norm: then the nearest
// share that keeps |v| <= max(max_speed, |v0|) is used instead, and one axis arrives early and
// waits. The axes are the field's, so the result depends a little on the heading to the target.
template <class T>
struct Trajectory2D {
  Trajectory1D<T> x, y;

  TIKI_HD static Trajectory2D make(const RobotParamsT<T>& r, Vec2T<T> p0, Vec2T<T> v0,
                                   Vec2T<T> target) {
    const bool move_x = target.x != p0.x || v0.x != T(0);
    const bool move_y = target.y != p0.y || v0.y != T(0);
    if (!move_x || !move_y) return build(r, p0, v0, target, move_x ? T(0) : T(1));

    // Sync search over m in (0, 1), share (1 - m, m) / |(1 - m, m)|: f(m) = x's time - y's time
    // grows with m. Bisection until f changes sign, then false position with the Illinois fix
    // (about 8 evaluations instead of 25 for bisection alone), always inside the bracket.
    const T tol = sizeof(T) < 8 ? T(1e-5) : T(1e-7);  // s, the axes' arrival mismatch accepted
    T lo = T(0), hi = T(1), f_lo = T(0), f_hi = T(0), m = T(0.5);
    bool have_lo = false, have_hi = false;
    int side = 0;
    for (int i = 0; i < kSyncIterations; ++i) {
      m = T(0.5) * (lo + hi);
      if (have_lo && have_hi) {
        const T secant = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if (secant > lo && secant < hi) m = secant;
      }
      T c, s;
      share(m, c, s);
      const T f = motion_detail::stop_time(target.x - p0.x, v0.x, r.max_speed * c,
                                           r.max_accel * c, r.max_brake * c) -
                  motion_detail::stop_time(target.y - p0.y, v0.y, r.max_speed * s,
                                           r.max_accel * s, r.max_brake * s);
      if (std::fabs(f) <= tol) break;
      if (f > T(0)) {
        hi = m;
        f_hi = f;
        have_hi = true;
        if (side > 0) f_lo *= T(0.5);
        side = 1;
      } else {
        lo = m;
        f_lo = f;
        have_lo = true;
        if (side < 0) f_hi *= T(0.5);
        side = -1;
      }
      if (hi - lo <= T(4) * eps()) break;
    }
    Trajectory2D best = build(r, p0, v0, target, m);
    const T v_cap = max_of(r.max_speed, v0.norm());
    if (best.peak_speed2() <= v_cap * v_cap * (T(1) + T(64) * eps())) return best;

    // An axis starts above its part of max_speed. The share that gives it exactly its starting
    // speed (or, above max_speed, the share along v0) cannot exceed the cap; bisect towards it.
    const T cx = std::fabs(v0.x) / v_cap, sy = std::fabs(v0.y) / v_cap;
    T c, s;
    share(m, c, s);
    T m_safe;
    if (s < sy) {
      const T cs = std::sqrt(max_of(T(1) - sy * sy, T(0)));
      m_safe = sy / (cs + sy);
    } else {
      const T sc = std::sqrt(max_of(T(1) - cx * cx, T(0)));
      m_safe = sc / (cx + sc);
    }
    m_safe = clamp(m_safe, kMinShare, T(1) - kMinShare);
    Trajectory2D safe = build(r, p0, v0, target, m_safe);
    T bad = m, good = m_safe;
    for (int i = 0; i < kSpeedIterations; ++i) {
      const T mid = T(0.5) * (bad + good);
      const Trajectory2D tr = build(r, p0, v0, target, mid);
      if (tr.peak_speed2() <= v_cap * v_cap * (T(1) + T(64) * eps())) {
        good = mid;
        safe = tr;
      } else {
        bad = mid;
      }
    }
    return safe;
  }

  TIKI_HD T duration() const { return max_of(x.duration(), y.duration()); }
  TIKI_HD Vec2T<T> position(T t) const { return {x.position(t), y.position(t)}; }
  TIKI_HD Vec2T<T> velocity(T t) const { return {x.velocity(t), y.velocity(t)}; }
  TIKI_HD Vec2T<T> acceleration(T t) const { return {x.acceleration(t), y.acceleration(t)}; }

  // The largest |v|^2 along the trajectory. Between phase changes of either axis both velocity
  // components are linear in t, so |v|^2 is convex there and peaks at a phase change.
  TIKI_HD T peak_speed2() const {
    T peak = x.v0 * x.v0 + y.v0 * y.v0;
    for (int k = 0; k < 2; ++k) {
      const Trajectory1D<T>& a = k == 0 ? x : y;
      for (int i = 1; i < a.n; ++i) {
        const Vec2T<T> v = velocity(a.t_start[i]);
        peak = max_of(peak, v.norm2());
      }
    }
    return peak;
  }

 private:
  static constexpr int kSyncIterations = 40;
  static constexpr int kSpeedIterations = 16;
  static constexpr T kMinShare = T(1e-3);
  TIKI_HD static constexpr T eps() { return sizeof(T) < 8 ? T(1.2e-7) : T(2.3e-16); }

  TIKI_HD static void share(T m, T& c, T& s) {
    const T inv = T(1) / std::sqrt((T(1) - m) * (T(1) - m) + m * m);
    c = (T(1) - m) * inv;
    s = m * inv;
  }
  TIKI_HD static Trajectory2D build(const RobotParamsT<T>& r, Vec2T<T> p0, Vec2T<T> v0,
                                    Vec2T<T> target, T m) {
    T c, s;
    share(m, c, s);
    Trajectory2D tr;
    tr.x = Trajectory1D<T>::make(p0.x, v0.x, target.x, r.max_speed * c, r.max_accel * c,
                                 r.max_brake * c);
    tr.y = Trajectory1D<T>::make(p0.y, v0.y, target.y, r.max_speed * s, r.max_accel * s,
                                 r.max_brake * s);
    return tr;
  }
};

// The earliest time at which the robot can be at target, passing through at any speed. Closed
// form, three square roots, no loops, no trigonometry (it runs millions of times on the GPU).
//
// After the reaction time (velocity kept: p1 = p0 + v0 * reaction_time) the motion splits into the
// component along the line p1 -> target (distance D, speed u) and the one across it (speed w):
//   along:  pass_time(D, u): moving away is braked at max_brake first, then accelerate at
//           max_accel up to max_speed (a speed above max_speed is braked at max_brake to it);
//   across: the sideways speed must be braked (|w| / max_brake, drifting w^2 / (2 max_brake) off
//           the line) and the robot must come back to the line: from rest, at max_accel, over
//           that drift (|w| / sqrt(max_accel max_brake) while under max_speed);
//   time_to_reach = reaction_time + max(along, across).
// Assumptions: each component is limited on its own (max_accel while its speed grows, max_brake
// while it shrinks, at most max_speed). Under these limits no motion is at target sooner, so the
// result is a lower bound (optimistic: safe for "can an opponent get there first", hopeful for a
// teammate), and it is exact whenever the faster component can be delayed to match the slower one:
// always for the across part; for the along part unless the robot approaches too fast to stop
// short of the target (u^2 > 2 max_brake D) and the across part takes longer than its latest
// (fully braked) pass; then a real robot must overshoot and come back later. It is never below the
// straight-line bound reaction_time + (time to cover D accelerating from |v0|) that SBIP prunes
// with, and it stayed below time_to_stop_at in every test (not a theorem: Trajectory2D splits the
// limits along the field's axes, not along the line).
//
// Along a ray target(s) = a + s dir the result is continuous in s everywhere except exactly at p1,
// where it drops to reaction_time (lower semicontinuous: the robot is there at once, while a point
// just beside p1 needs it to turn first; a real robot's reach time has the same dip). Its local
// slope is at most max(1/max_speed, 1/sqrt(2 max_accel D)) + K |v0| / D for D = |target - p1| and
// K = max(1/max_accel, 1/max_brake + 1/sqrt(max_accel max_brake), (1 + |v0|/max_speed)/max_brake),
// so a ray passing p1 at distance h has no jumps, only slopes bounded through h. Along a ray from
// p1 it is non-decreasing in s (the along part grows, the across part is constant).
//
// This form takes what does not depend on the target made already: the limits l, the reaction
// time and p1 (for callers that ask one robot about many targets); the form below makes them.
// WithinLimit: the robot is no faster than its limit (|v0| <= vmax), so the braking down to vmax
// is left out (pass_time_within_limit): the same times, less work in a vectorised loop.
template <bool WithinLimit = false, class T>
TIKI_HD inline T time_to_reach(const motion_detail::LimitsT<T>& l, T reaction_time, Vec2T<T> p1, Vec2T<T> v0,
                               Vec2T<T> target) {
  const Vec2T<T> d = target - p1;
  const T dist2 = d.norm2();
  const T dist = std::sqrt(dist2);
  const T inv = T(1) / dist;
  const T u = v0.dot(d) * inv;
  const T w = std::fabs(v0.cross(d)) * inv;
  const T along = WithinLimit ? motion_detail::pass_time_within_limit(dist, u, l) : motion_detail::pass_time(dist, u, l);
  const T across = w * l.inv_b + motion_detail::run_time_from_rest(w * w * (T(0.5) * l.inv_b), l);
  return dist2 > T(0) ? reaction_time + max_of(along, across) : reaction_time;  // at p1: at once
}

template <class T>
TIKI_HD inline T time_to_reach(const RobotParamsT<T>& r, Vec2T<T> p0, Vec2T<T> v0,
                               Vec2T<T> target) {
  return time_to_reach(motion_detail::LimitsT<T>(r), r.reaction_time, p0 + v0 * r.reaction_time, v0, target);
}

// The time to be at target and at rest there (free kicks, positioning): the reaction time, then
// the Trajectory2D the robot would drive. Not closed form (a bracketed search of about 9 steps,
// under a microsecond on a PC): for the CPU and for a few calls per frame on the GPU, not for
// the interception search.
template <class T>
TIKI_HD T time_to_stop_at(const RobotParamsT<T>& r, Vec2T<T> p0, Vec2T<T> v0, Vec2T<T> target) {
  return r.reaction_time +
         Trajectory2D<T>::make(r, p0 + v0 * r.reaction_time, v0, target).duration();
}

}  // namespace tiki::model
