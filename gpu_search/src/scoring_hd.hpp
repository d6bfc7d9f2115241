// The five features of a pass and its score, on plain arrays so that the host (every backend) and
// the GPU run the same code. C++17 and model/ only: nvcc compiles it too.
#pragma once

#include <cmath>

#include "tiki/model/field.hpp"
#include "tiki/model/hd.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::gpu_search::scoring {

using model::Vec2;

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxShadows = 32;

struct Features {
  double time, shot_angle, goal_distance, refraction, margin;
};
struct Weights {
  double time, shot_angle, goal_distance, refraction, margin;
};

// Opponent positions as a plain array.
struct Points {
  const Vec2* p;
  TIKI_HD Vec2 operator()(int i) const { return p[i]; }
};

// The largest angle (rad) at p into their goal mouth not shadowed by circles of radius r around
// the n opponents, whose positions pos(i) gives.
template <class Positions>
TIKI_HD double open_goal_angle(const model::Field& field, Vec2 p, const Positions& pos, int n,
                               double r) {
  const Vec2 left = field.post(true, true), right = field.post(true, false);
  if (p.x >= left.x) return 0.0;  // on or behind their goal line: no mouth to see
  const double lo = (right - p).angle(), hi = (left - p).angle();
  const double goal_dist = (field.their_goal() - p).norm();
  // Shadows, clipped to the mouth's span, kept sorted by their start; then the largest gap.
  double sa[kMaxShadows], sb[kMaxShadows];
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 d = pos(i) - p;
    const double dist = d.norm();
    if (dist <= r) return 0.0;
    if (dist > goal_dist + r || m == kMaxShadows) continue;  // behind the goal line: shadows nothing
    const double half = std::asin(r / dist), phi = d.angle();
    const double a = model::max_of(phi - half, lo), b = model::min_of(phi + half, hi);
    if (!(a < b)) continue;
    int k = m++;
    for (; k > 0 && sa[k - 1] > a; --k) {
      sa[k] = sa[k - 1];
      sb[k] = sb[k - 1];
    }
    sa[k] = a;
    sb[k] = b;
  }
  double best = 0, from = lo;
  for (int i = 0; i < m; ++i) {
    best = model::max_of(best, sa[i] - from);
    from = model::max_of(from, sb[i]);
  }
  return model::max_of(best, hi - from);
}

// Features of receiving at point at time t (s) with the ball travelling along ball_dir (unit),
// the first opponent at opp_t; r: the opponents' shadow radius (robot + ball).
template <class Positions>
TIKI_HD Features features_at(const model::Field& f, const Positions& opps, int n_opps, double r,
                             double margin_cap, Vec2 point, Vec2 ball_dir, double t,
                             double opp_t) {
  const Vec2 to_goal = f.their_goal() - point;
  Features out;
  out.time = t;
  out.shot_angle = open_goal_angle(f, point, opps, n_opps, r) / kPi;
  out.goal_distance = to_goal.norm() / std::hypot(f.length, f.width);
  // Refraction: the angle at the receiver between where the ball comes from (-ball_dir) and the
  // shot, i.e. how far the receiver turns to redirect it: 0 straight back, pi from its back (the
  // ball's own deflection, ball_dir against the shot, would favour a ball that cannot be kicked).
  const double n = to_goal.norm();
  const double c = n > 0 ? model::clamp(-ball_dir.dot(to_goal) / n, -1.0, 1.0) : 1.0;
  out.refraction = std::acos(c) / kPi;
  out.margin = model::min_of(opp_t - t, margin_cap);
  return out;
}

TIKI_HD inline double score_of(const Weights& w, const Features& f) {
  return w.margin * f.margin + w.shot_angle * f.shot_angle - w.time * f.time -
         w.goal_distance * f.goal_distance - w.refraction * f.refraction;
}

}  // namespace tiki::gpu_search::scoring
