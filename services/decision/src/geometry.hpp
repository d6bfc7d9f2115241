// The distances the set plays keep (the rules' numbers plus a margin for tracking error) and the
// shapes a target is pushed out of: a circle, a stadium (a segment's surroundings), a rectangle.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "tiki/model/ball.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/rules.hpp"

namespace tiki::decision {

namespace rules = model::rules;

inline constexpr double kRobotRadius = model::RobotParams{}.radius;  // m
inline constexpr double kBallRadius = model::BallParams{}.radius;    // m
inline constexpr double kCentreCircleRadius = 0.5;  // m, the field's (both divisions)
inline constexpr double kMargin = 0.06;  // m beyond each distance the rules set
inline constexpr double kStopSpeed = rules::kStopMaxRobotSpeed - 0.3;  // m/s
// Robot centre to ball centre while keeping off the ball (the rules measure from the body).
inline constexpr double kBallClear = rules::kStopBallDistance + kRobotRadius + kMargin;
// Robot centre to a placement's lane (the segment ball - designated position).
inline constexpr double kLaneClear = rules::kPlacementLineDistance + kRobotRadius + kMargin;
// The same distance as the skills' keep-off radius (ball centre to the robot's body).
inline constexpr double kKeepOff = rules::kStopBallDistance + kMargin;

inline model::Vec2 out_of_circle(model::Vec2 p, model::Vec2 c, double r) {
  const model::Vec2 d = p - c;
  if (d.norm() >= r) return p;
  return c + (d.norm() > 1e-6 ? d.unit() : model::Vec2{-1, 0}) * r;
}

// On the floor inside the field lines' surroundings, where a robot fits.
inline model::Vec2 on_floor(model::Vec2 p, const model::Field& f) {
  const auto a = f.playing_area().grown(std::max(0.0, f.boundary - kRobotRadius - 0.05));
  return {std::clamp(p.x, a.min.x, a.max.x), std::clamp(p.y, a.min.y, a.max.y)};
}

// Out of the points within r of segment a-b, sideways (away from the segment). By a goal or touch
// line that side can lie off the floor, where on_floor would put the point back inside (a lane
// along our goal line held our defenders on it): then the nearest of the other side and the two
// ends that lies on the floor.
inline model::Vec2 out_of_stadium(model::Vec2 p, model::Vec2 a, model::Vec2 b, double r, const model::Field& f) {
  const model::Vec2 ab = b - a;
  const double len2 = ab.norm2();
  const double s = len2 > 1e-12 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const model::Vec2 q = a + ab * s;
  const model::Vec2 d = p - q;
  if (d.norm() >= r) return p;
  model::Vec2 away = d.unit();
  if (d.norm() < 1e-6) {  // on the segment: to the side nearer the field's middle
    away = model::Vec2{-ab.y, ab.x}.unit();
    if (away.dot(-q) < 0) away = -away;
    if (len2 <= 1e-12) away = {-1, 0};
  }
  const model::Vec2 out = q + away * r;
  auto on_the_floor = [&](model::Vec2 c) { return model::distance(on_floor(c, f), c) < 1e-9; };
  if (on_the_floor(out)) return out;
  const model::Vec2 u = len2 > 1e-12 ? ab.unit() : model::Vec2{1, 0};
  const model::Vec2 n{-u.y, u.x};
  const double e = r + 1e-3;
  model::Vec2 best = out;
  double best_d = std::numeric_limits<double>::infinity();
  for (const model::Vec2 c : {q + n * e, q - n * e, a - u * e, b + u * e}) {
    if (!on_the_floor(c) || model::distance(p, c) >= best_d) continue;
    best = c;
    best_d = model::distance(p, c);
  }
  return best;
}

}  // namespace tiki::decision
