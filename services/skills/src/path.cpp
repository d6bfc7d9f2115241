#include "tiki/skills/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tiki::skills {

using model::Vec2;
using Rect = model::RectT<double>;

namespace {

constexpr double kCornerExtra = 0.03;  // m: corners are planned this far beyond an area's edge
constexpr double kNearCorner = 0.08;   // m: a corner this close has been reached
// m a robot turning at a corner may drift on past it: the turn begins kNearCorner before the
// corner, which lies kCornerExtra beyond what the robot keeps from the area
constexpr double kTurnRoom = kNearCorner + kCornerExtra;
// m a field robot keeps from our defense area beyond its body: a millimetre of tracking error
// there is a penalty (a defender touching the ball partly inside)
constexpr double kAreaTracking = 0.03;
constexpr double kAreaSlack = 0.02;  // m short of an area's edge a robot brakes to stand
constexpr double kSideClear = 0.05;  // m beyond the ball's circle a way round it is checked ...
constexpr int kArcSamples = 12;      // ... at this many points

// The part of segment a-b inside r, longer than a graze.
bool crosses(const Rect& r, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len < 1e-9) return r.contains(a);
  double s0 = 0, s1 = 0;
  return r.clip(a, d / len, len, s0, s1) && s1 - s0 > 1e-6;
}

Rect floor_for_centre(const Keepout& k) {
  return k.field.playing_area().grown(k.field.boundary - k.robot_radius);
}

// Around a rectangle: the corner (of r grown a little) that makes the shortest way to t and
// can be reached straight, skipping one already reached and those off the floor. The way on from
// a corner whose leg to t would cut r goes by a second corner (a rectangle is gone round by two
// at most): counting only the straight leg picks the near corner on the wrong side.
bool corner_around(const Rect& r, Vec2 p, Vec2 t, const Keepout& k, Vec2& out) {
  const Rect g = r.grown(kCornerExtra);
  const Rect floor = floor_for_centre(k);
  const Vec2 corners[] = {g.min, {g.max.x, g.min.y}, g.max, {g.min.x, g.max.y}};
  const double inf = std::numeric_limits<double>::infinity();
  auto on_from = [&](Vec2 c) {
    if (!crosses(r, c, t)) return model::distance(c, t);
    double best = inf;
    for (const Vec2 c2 : corners) {
      if (!floor.contains(c2) || model::distance(c, c2) < 1e-9 || crosses(r, c, c2) || crosses(r, c2, t)) continue;
      best = std::min(best, model::distance(c, c2) + model::distance(c2, t));
    }
    return best < inf ? best : model::distance(c, t) + 10.0;  // no way round found: last resort
  };
  double best = inf;
  for (const Vec2 c : corners) {
    if (!floor.contains(c) || model::distance(p, c) < kNearCorner || crosses(r, p, c)) continue;
    const double len = model::distance(p, c) + on_from(c);
    if (len < best) {
      best = len;
      out = c;
    }
  }
  return best < inf;
}

}  // namespace

Rect our_area_for_centre(const Keepout& k) {
  return k.field.our_defense_area().grown(k.robot_radius + kAreaTracking);
}
Rect their_area_for_centre(const Keepout& k) {
  return k.field.their_defense_area().grown(k.robot_radius + k.their_margin);
}

Vec2 legal_target(Vec2 t, const Keepout& k) {
  const Rect floor = floor_for_centre(k);
  t = {std::clamp(t.x, floor.min.x, floor.max.x), std::clamp(t.y, floor.min.y, floor.max.y)};
  t = k.field.out_of_defense_area(their_area_for_centre(k), t);
  if (k.our_area) t = k.field.out_of_defense_area(our_area_for_centre(k), t);
  if (k.ball_radius > 0 && model::distance(t, k.ball) < k.ball_radius) {
    const Vec2 away = (t - k.ball).norm() > 1e-6 ? (t - k.ball).unit() : Vec2{-1, 0};
    t = k.ball + away * k.ball_radius;
  }
  return t;
}

Vec2 next_waypoint(Vec2 p, Vec2 t, const Keepout& k) {
  Vec2 w = t;
  const Rect theirs = their_area_for_centre(k), ours = our_area_for_centre(k);
  if (theirs.contains(p)) return k.field.out_of_defense_area(theirs, p);
  if (k.our_area && ours.contains(p)) return k.field.out_of_defense_area(ours, p);

  // Round the ball: head along the tangent on the target's side, past the tangent point; the
  // other side when that way round leads into a defense area or off the floor (a ball lying by
  // an area's edge is gone round on the field's side).
  const double R = k.ball_radius;
  if (R > 0 && model::distance_to_segment(k.ball, p, t) < R) {
    const Vec2 cp = (p - k.ball).norm() > 1e-6 ? p - k.ball : p - t;
    const double d = cp.norm();
    const Rect floor = floor_for_centre(k);
    auto blocked = [&](Vec2 q) {
      return !floor.contains(q) || theirs.contains(q) || (k.our_area && ours.contains(q));
    };
    // The arc round the ball from the robot to the target, one way or the other.
    auto arc_blocked = [&](double way) {
      const Vec2 ct = t - k.ball;
      double sweep = std::remainder(ct.angle() - cp.angle(), 2 * std::numbers::pi);
      if (sweep * way < 0) sweep += way * 2 * std::numbers::pi;
      for (int i = 1; i <= kArcSamples; ++i) {
        const double a = cp.angle() + sweep * i / kArcSamples;
        if (blocked(k.ball + Vec2::polar(std::min(R + kSideClear, std::max(R, ct.norm())), a))) return true;
      }
      return false;
    };
    double side = cp.cross(t - k.ball) >= 0 ? 1.0 : -1.0;  // which way round is shorter
    if (arc_blocked(side) && !arc_blocked(-side)) side = -side;
    const Vec2 round = Vec2{-cp.y, cp.x}.unit() * side;
    if (d < R) {
      // Inside (tracking error, or started there): leave straight when the way leads out, else
      // along the circle's edge.
      if ((t - p).dot(cp) < 0) w = k.ball + cp.unit() * R + round * k.lookahead;
    } else {
      const double a = std::acos(std::min(1.0, R / d));
      const Vec2 touch = k.ball + Vec2::polar(R, cp.angle() + side * a);
      const Vec2 along = (touch - p).norm() > 1e-6 ? (touch - p).unit() : round;
      w = touch + along * k.lookahead;
      // Past the tangent point into an area (a target squeezed between the ball and an area's
      // edge): the tangent point itself, or the way round the area would lead off elsewhere.
      auto cuts = [&](Vec2 q) { return crosses(theirs, p, q) || (k.our_area && crosses(ours, p, q)); };
      if (cuts(w) && !cuts(touch)) w = touch;
    }
  }
  // Round the defense areas the leg would cut.
  for (const Rect* r : {&theirs, k.our_area ? &ours : nullptr}) {
    if (r != nullptr && crosses(*r, p, w)) {
      Vec2 c;
      if (corner_around(*r, p, w, k, c)) w = c;
    }
  }
  return w;
}

Vec2 area_limit(Vec2 p, Vec2 v, Vec2 t, const Keepout& k, double brake) {
  const Rect theirs = their_area_for_centre(k), ours = our_area_for_centre(k);
  for (const Rect* r : {&theirs, k.our_area ? &ours : nullptr}) {
    if (r == nullptr) continue;
    if (r->contains(p)) {  // inside its keep-off already (tracking error): no deeper
      const Vec2 out = k.field.out_of_defense_area(*r, p) - p;
      if (out.norm() > 1e-9 && v.dot(out) < 0) v -= out.unit() * v.dot(out.unit());
      continue;
    }
    const Vec2 q{std::clamp(p.x, r->min.x, r->max.x), std::clamp(p.y, r->min.y, r->max.y)};
    const Vec2 d = q - p;
    const double gap = d.norm();
    if (gap < 1e-9 || model::distance(p, t) < gap - kAreaSlack) continue;
    const Vec2 n = d / gap;
    const double in = v.dot(n), allowed = std::sqrt(2 * brake * std::max(0.0, gap - kAreaSlack));
    if (in > allowed) v -= n * (in - allowed);
  }
  return v;
}

double turn_speed(Vec2 p, Vec2 way, Vec2 t, const Keepout& k, double accel) {
  if (model::distance(way, t) < 1e-6 || model::distance(p, way) < 1e-6) return std::numeric_limits<double>::infinity();
  const Vec2 in = (way - p).unit();
  const Vec2 next = next_waypoint(way, t, k);
  if (model::distance(next, way) < 1e-6) return std::numeric_limits<double>::infinity();
  const Vec2 out = (next - way).unit();
  // The share of the speed that must go: what is across the next leg (all of it past a right angle).
  const double across = in.dot(out) >= 0 ? std::fabs(in.cross(out)) : 1.0;
  return std::sqrt(2 * accel * kTurnRoom) / std::max(across, 1e-3);
}

}  // namespace tiki::skills
