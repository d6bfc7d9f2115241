// Defense: defenders on our defense area's line where the shot lines from the ball to our goal
// cross it (one line per defender, spread across the mouth); markers between the most dangerous
// opponents (nearest our goal, in our part of the field) and the ball, blocking the pass to them.
// The keeper's KEEP_GOAL covers the ball-goal angle; the robot SBIP says gets their pass first
// intercepts it (the attacker's INTERCEPT).
#include <algorithm>
#include <cmath>

#include "geometry.hpp"
#include "paper.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::decision::paper {

std::vector<Vec2> defend_points(const Ctx& c, int n) {
  const model::Field& field = c.f.s.field;
  const auto area = field.our_defense_area().grown(kRobotRadius + kMargin + 0.02);
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double y = field.goal_width * ((i + 0.5) / n - 0.5);
    const Vec2 aim{-field.half_length(), y};
    const Vec2 d = c.ball - aim;
    const double len = d.norm();
    const Vec2 u = len > 1e-6 ? d / len : Vec2{1, 0};
    double s0 = 0, s1 = 0;
    // Where the ray from the goal towards the ball leaves the area (a ball inside it too).
    const bool hit = area.clip(aim, u, len + field.length, s0, s1);
    out.push_back(aim + u * (hit ? s1 : field.defense_depth + kRobotRadius));
  }
  return out;
}

std::vector<const Robot*> dangerous(const Ctx& c) {
  const model::Field& field = c.f.s.field;
  const auto their_area = field.their_defense_area();
  std::vector<const Robot*> out;
  const Robot* on_ball = nullptr;
  double nearest = 0.5;  // m: an opponent this near the ball has it (no marking: the attacker's)
  for (const auto& o : view(c.f.world.theirs)) {
    const double d = model::distance(vec(o.pos), c.ball);
    if (d < nearest) {
      nearest = d;
      on_ball = &o;
    }
  }
  for (const auto& o : view(c.f.world.theirs)) {
    if (&o == on_ball || their_area.contains(vec(o.pos)) || o.pos.x > c.t.mark_max_x) continue;
    out.push_back(&o);
  }
  std::sort(out.begin(), out.end(), [&](auto* a, auto* b) {
    return model::distance(vec(a->pos), field.our_goal()) < model::distance(vec(b->pos), field.our_goal());
  });
  return out;
}

Vec2 mark_point(const Ctx& c, const Robot& o) {
  const Vec2 p = vec(o.pos);
  const Vec2 d = c.ball - p;
  return p + (d.norm() > 1e-6 ? d.unit() : Vec2{-1, 0}) * std::min(c.t.mark_gap, 0.5 * d.norm());
}

bool theirs_first(const Ctx& c) {
  double ours = 1e9, theirs = 1e9;
  for (const auto* r : c.f.players) {
    if (r != c.f.keeper) ours = std::min(ours, ball_time(c, *r, true));
  }
  for (const auto& o : view(c.f.world.theirs)) theirs = std::min(theirs, ball_time(c, o, false));
  return theirs < ours;
}

}  // namespace tiki::decision::paper
