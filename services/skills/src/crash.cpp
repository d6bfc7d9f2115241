#include "tiki/skills/crash.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/model/rules.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kBrakeShare = 0.5;  // of max_brake counted on: the other may not brake at all
constexpr int kPasses = 2;           // limiting against one robot may close on another
constexpr double kTouching = 0.015;  // m between the bodies: in contact (within tracking error)
}  // namespace

Vec2 crash_limit(std::uint8_t id, Vec2 p, Vec2 v, double vmax, bool touch, const Obstacles& obs,
                 const Settings& s) {
  const double at_contact = touch ? std::max(0.0, model::rules::kCrashSpeed - s.crash_margin) : 0.0;
  const double body = 2 * s.robot.radius;
  const double b = kBrakeShare * s.robot.max_brake;
  for (int pass = 0; pass < kPasses; ++pass) {
    for (const Mover& m : obs.all()) {
      if (m.ours && m.id == id) continue;
      const Vec2 d = m.pos - p;
      const double dist = d.norm();
      if (dist < 1e-6 || dist > body + 2.0) continue;
      const Vec2 n = d / dist;
      const double closing = (v - m.vel).dot(n);
      // Touching already: no more driving into it (that pushes it back, a foul); along it is free.
      const bool touching = dist - body < kTouching;
      if (closing <= (touching ? 0.0 : at_contact)) continue;
      const double gap = std::max(0.0, dist - body - closing * s.robot.reaction_time);
      const double allowed = touching ? 0.0 : std::sqrt(at_contact * at_contact + 2 * b * gap);
      // Our own approach only, down to standing (crash.hpp: no fleeing).
      if (closing > allowed) v -= n * std::min(closing - allowed, std::max(0.0, v.dot(n)));
    }
  }
  const double speed = v.norm();
  return speed > vmax ? v * (vmax / speed) : v;
}

}  // namespace tiki::skills
