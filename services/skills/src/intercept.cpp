// INTERCEPT: a rolling ball is met at the first point of its path (inside the field, outside the
// defense areas it may not enter) where the robot can be at rest kEarly before the ball (model/'s
// time_to_stop_at: a catch needs the robot there and turned to the ball, not running into its
// path), then caught there (catch.cpp); a robot behind the ball goes round it on the way rather
// than knocking it on. A ball it can meet at rest nowhere in time is touched as early as it can
// be (model/'s SBIP point, what the decider counts on). A robot already on the ball's line ahead
// of it catches it where it is. A ball at rest is taken from where the robot is, front first,
// dribbler on. RECEIVED once the ball is at the front.
#include <algorithm>
#include <cmath>

#include "tiki/common/vec.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/model/robot_motion.hpp"
#include "tiki/model/sbip.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kBallMoving = 0.2;  // m/s: slower is a ball at rest
constexpr double kEarly = 0.1;       // s at the meeting point before the ball
constexpr double kStep = 0.04;       // s between the points of the path tried
constexpr double kHorizon = 4.0;     // s of the path tried
constexpr double kKeep = 0.1;        // s late past kEarly at last frame's point before another is sought ...
constexpr double kOffLine = 0.1;     // m ... or this far off the ball's line (it was deflected)
}  // namespace

Step intercept(const Scene& sc, Memory& m) {
  const Vec2 b = sc.ball(), v = sc.ball_vel(), p = sc.pos();
  if (v.norm() < kBallMoving) {
    const Vec2 from = (b - p).norm() > 1e-6 ? (b - p).unit() : Vec2{1, 0};
    return catch_ball(sc, b - from * sc.at_bar(), true);
  }
  // A ball seen rolling: its switch speed is its speed.
  const auto ball = model::FlatBall::from_state(sc.s.ball, b, v, v.norm());
  const Vec2 rv = vec(sc.robot.vel);
  const auto their_area = sc.field.their_defense_area().grown(sc.s.robot.radius + sc.s.defense_margin);
  const auto our_area = sc.field.our_defense_area().grown(sc.s.robot.radius);
  // s the robot is late at point q of the path, reached by the ball after t (1e18: it may not go
  // there). The robot goes to q itself (catch.cpp): the ball touches its bar at_bar() before q.
  auto late = [&](Vec2 q, double t) {
    if (!sc.field.inside(q) || their_area.contains(q) || (!sc.keeper && our_area.contains(q))) return 1e18;
    const double touch = ball.time_at_distance(std::max(0.0, ball.dir.dot(q - b) - sc.at_bar()));
    return model::time_to_stop_at(sc.s.robot, p, rv, q) + kEarly - std::min(t, touch);
  };
  // Already on the ball's line ahead of it (a receiver giving way, a robot the ball runs at):
  // caught where it is.
  const bool on_line = std::fabs(ball.dir.cross(p - b)) < sc.reach() && ball.dir.dot(p - b) > 0;
  if (on_line) m.set = false;
  Vec2 early = b;
  if (!on_line) {
    // Last frame's point while the robot still makes it (a point chosen afresh each frame runs
    // ahead of a robot that is fast across the ball's line); else the first point it makes in time.
    const double along = ball.dir.dot(m.at - b);
    if (!m.set || along <= 0 || std::fabs(ball.dir.cross(m.at - b)) > kOffLine ||
        late(m.at, ball.time_at_distance(along)) > kEarly + kKeep) {
      m.set = false;
      for (double t = 0; t < std::min(kHorizon, ball.t_stop + kStep) && !m.set; t += kStep) {
        const Vec2 q = b + ball.dir * ball.distance(t);
        if (late(q, t) <= 0) m = {true, q, 0};
      }
    }
    if (!m.set) {  // nowhere at rest in time: touch it as early as it can (model/'s SBIP)
      model::Interceptor r{sc.s.robot, p, rv};
      r.keeper = sc.keeper;
      r.dribbler = true;
      model::SbipLimitsT<double> lim;
      lim.field = sc.field;
      const auto hit = model::sbip(ball, sc.s.ball, r, lim);
      early = hit.found ? hit.point : ball.stop_point();
    }
  }
  const Vec2 meet = on_line ? p : m.set ? m.at : early;
  Step st = catch_ball(sc, meet, true);
  if (st.phase != tiki_msg_SKILL_RECEIVED && v.dot(p - b) < 0) {
    st.drive.keep_off = sc.reach() + sc.s.keep_off_margin;  // behind it: round, not into it
  }
  st.drive.keeper = sc.keeper;
  return st;
}

}  // namespace tiki::skills
