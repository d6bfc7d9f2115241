#include "tiki/gpu_search/shot_search.hpp"

#include <cmath>

#include "tiki/model/sbip.hpp"

namespace tiki::gpu_search {

ShotResult shot_search(const ShotInput& in) {
  ShotResult out;
  const int n = std::max(1, in.rays);
  out.ray_margin.assign(static_cast<std::size_t>(n), -1e9);
  const double x = in.field.half_length();
  // Rays end a ball radius inside the posts, so that a ball on them is in.
  const double half = 0.5 * in.field.goal_width - in.ball.radius;
  std::vector<Vec2> target(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double y = n > 1 ? -half + 2 * half * i / (n - 1) : 0.0;
    const Vec2 t{x, y};
    target[static_cast<std::size_t>(i)] = t;
    const Vec2 d = t - in.origin;
    const auto ball = model::FlatBall::kick(in.ball, in.origin, in.kick_speed, d.angle());
    // The whole ball over the line: its centre a radius beyond it.
    const double t_goal = ball.time_at_distance(d.norm() + in.ball.radius);
    if (t_goal >= model::never<double>()) continue;  // stops short
    model::SbipLimitsT<double> lim;
    lim.field = in.field;
    lim.respect_field = false;  // the search ends at the goal line anyway
    lim.t_max = t_goal;
    double first = 1e9;
    for (const auto& o : in.theirs) {
      model::Interceptor r;
      r.params = in.their_params;
      r.pos = o.pos;
      r.vel = o.vel;
      r.keeper = o.keeper;
      const auto res = model::sbip(ball, in.ball, r, lim);
      if (res.found) first = std::min(first, res.t);
    }
    out.ray_margin[static_cast<std::size_t>(i)] = first >= 1e9 ? 1e9 : first - t_goal;
  }
  // The widest run of safe rays; its middle is the target.
  int best_from = -1, best_len = 0;
  for (int i = 0; i < n;) {
    if (out.ray_margin[static_cast<std::size_t>(i)] <= in.margin_threshold) {
      ++i;
      continue;
    }
    int j = i;
    while (j < n && out.ray_margin[static_cast<std::size_t>(j)] > in.margin_threshold) ++j;
    if (j - i > best_len) best_len = j - i, best_from = i;
    i = j;
  }
  if (best_from < 0) return out;
  out.found = true;
  const auto a = target[static_cast<std::size_t>(best_from)] - in.origin;
  const auto b = target[static_cast<std::size_t>(best_from + best_len - 1)] - in.origin;
  out.open_angle = std::abs(std::remainder(b.angle() - a.angle(), 2 * M_PI));
  const int mid = best_from + best_len / 2;
  out.target = target[static_cast<std::size_t>(mid)];
  out.margin = out.ray_margin[static_cast<std::size_t>(mid)];
  return out;
}

}  // namespace tiki::gpu_search
