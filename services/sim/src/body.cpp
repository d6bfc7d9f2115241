#include "body.hpp"

#include <algorithm>
#include <cmath>

namespace tiki::sim {

using model::Vec2;

namespace {

// The point of segment a-b nearest p.
Vec2 nearest_on(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + ab * t;
}

}  // namespace

Body::Body(const model::RobotParams& spec, const SimRobotParams& sim)
    : radius_(spec.radius),
      front_(sim.front_distance(spec)),
      front_half_(std::sqrt(std::max(0.0, spec.radius * spec.radius - front_ * front_))),
      bar_(spec.center_to_dribbler),
      bar_half_(std::min(spec.dribbler_width / 2, front_half_)),
      mouth_(spec.center_to_dribbler < front_ - 1e-9) {
  if (mouth_) {
    // The mouth's sides run from the bar to the front, or to the round body where the bar is
    // wider than the front.
    bar_half_ = std::min(spec.dribbler_width / 2,
                         std::sqrt(std::max(0.0, spec.radius * spec.radius - bar_ * bar_)));
  }
}

Body::Contact Body::touch(Vec2 p, double ball_radius) const {
  // The outline as segments (front, mouth, bar), each with whether it is the bar; the round part
  // beside the front's ends is checked apart.
  struct Segment {
    Vec2 a, b;
    bool bar;
  };
  Segment segs[5];
  int n = 0;
  if (mouth_) {
    const double side_end = std::min(front_, std::sqrt(std::max(0.0, radius_ * radius_ - bar_half_ * bar_half_)));
    segs[n++] = {{bar_, -bar_half_}, {bar_, bar_half_}, true};
    segs[n++] = {{bar_, bar_half_}, {side_end, bar_half_}, false};
    segs[n++] = {{bar_, -bar_half_}, {side_end, -bar_half_}, false};
    if (bar_half_ < front_half_) {
      segs[n++] = {{front_, bar_half_}, {front_, front_half_}, false};
      segs[n++] = {{front_, -bar_half_}, {front_, -front_half_}, false};
    }
  } else {
    segs[n++] = {{front_, -bar_half_}, {front_, bar_half_}, true};
    if (bar_half_ < front_half_) {
      segs[n++] = {{front_, bar_half_}, {front_, front_half_}, false};
      segs[n++] = {{front_, -bar_half_}, {front_, -front_half_}, false};
    }
  }
  const bool in_mouth = mouth_ && p.x > bar_ && std::abs(p.y) < bar_half_;
  const bool inside = p.norm() < radius_ && p.x < front_ && !in_mouth;

  double best = 1e18, bar_dist = 1e18;
  Vec2 q_best;
  bool round = false;
  for (int i = 0; i < n; ++i) {
    const Vec2 q = nearest_on(segs[i].a, segs[i].b, p);
    const double d = (p - q).norm();
    if (segs[i].bar) bar_dist = d;
    if (d < best) {
      best = d;
      q_best = q;
      round = false;
    }
  }
  // The round part: where the point lies beside the front, its nearest point is on the circle.
  const double front_angle = std::atan2(front_half_, front_);
  if (std::abs(std::atan2(p.y, p.x)) >= front_angle) {
    const double pn = p.norm();
    const Vec2 q = pn > 1e-12 ? p * (radius_ / pn) : Vec2{-radius_, 0.0};
    const double d = (p - q).norm();
    if (d < best) {
      best = d;
      q_best = q;
      round = true;
    }
  }
  Contact c;
  c.round = round;
  const Vec2 out = inside ? q_best - p : p - q_best;
  const double len = out.norm();
  c.normal = len > 1e-12 ? out * (1.0 / len) : (round && p.norm() > 1e-12 ? p.unit() : Vec2{1.0, 0.0});
  c.gap = (inside ? -best : best) - ball_radius;
  c.bar_gap = (inside ? -bar_dist : bar_dist) - ball_radius;
  return c;
}

double Body::held_half_width(double ball_radius) const {
  if (!mouth_) return bar_half_;
  // Against the bar the ball's centre lies a ball radius ahead of it; the mouth's edges at the
  // front must stay a ball radius away.
  const double ahead = bar_ + ball_radius - front_;
  const double clear = std::sqrt(std::max(0.0, ball_radius * ball_radius - ahead * ahead));
  return std::max(0.0, bar_half_ - (ahead < ball_radius ? clear : 0.0));
}

}  // namespace tiki::sim
