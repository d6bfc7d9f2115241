// The five features of a pass and its score, shared by every backend.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tiki/gpu_search/pass_search.hpp"

namespace tiki::gpu_search {

double open_goal_angle(const model::Field& field, Vec2 p, const std::vector<RobotState>& theirs,
                       double r) {
  const Vec2 left = field.post(true, true), right = field.post(true, false);
  if (p.x >= left.x) return 0.0;  // on or behind their goal line: no mouth to see
  const double lo = (right - p).angle(), hi = (left - p).angle();
  const double goal_dist = (field.their_goal() - p).norm();
  // Shadows, clipped to the mouth's span, then the largest gap between them.
  struct Span {
    double a, b;
  };
  Span sh[32];
  int n = 0;
  for (const RobotState& o : theirs) {
    const Vec2 d = o.pos - p;
    const double dist = d.norm();
    if (dist <= r) return 0.0;
    if (dist > goal_dist + r || n == 32) continue;  // behind the goal line: shadows nothing
    const double half = std::asin(r / dist), phi = d.angle();
    const double a = std::max(phi - half, lo), b = std::min(phi + half, hi);
    if (a < b) sh[n++] = {a, b};
  }
  std::sort(sh, sh + n, [](const Span& x, const Span& y) { return x.a < y.a; });
  double best = 0, from = lo;
  for (int i = 0; i < n; ++i) {
    best = std::max(best, sh[i].a - from);
    from = std::max(from, sh[i].b);
  }
  return std::max(best, hi - from);
}

Features features_at(const PassSearchInput& in, Vec2 point, Vec2 ball_dir, double t, double opp_t) {
  constexpr double pi = std::numbers::pi;
  const model::Field& f = in.field;
  const double r = in.their_params.radius + in.ball.radius;
  const Vec2 to_goal = f.their_goal() - point;
  Features out;
  out.time = t;
  out.shot_angle = open_goal_angle(f, point, in.theirs, r) / pi;
  out.goal_distance = to_goal.norm() / std::hypot(f.length, f.width);
  const double n = to_goal.norm();
  const double c = n > 0 ? std::clamp(ball_dir.dot(to_goal) / n, -1.0, 1.0) : 1.0;
  out.refraction = std::acos(c) / pi;
  out.margin = std::min(opp_t - t, in.margin_cap);
  return out;
}

double score_of(const Weights& w, const Features& f) {
  return w.margin * f.margin + w.shot_angle * f.shot_angle - w.time * f.time -
         w.goal_distance * f.goal_distance - w.refraction * f.refraction;
}

}  // namespace tiki::gpu_search
