// RECEIVE: be at the point, facing the ball, dribbler on (RECEIVING), and catch it (catch.cpp:
// met on its line, given way to); RECEIVED once the ball is at the front and no longer runs from
// the robot.
// With a redirect target, one touch: the robot stands with its front on the ball's line, facing
// the target, the kicker armed; the kicker sends the ball along the heading the moment it touches
// (KICKED once it runs towards the target).
#include <cmath>

#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kThere = 0.03;      // m from the receive point: in place
constexpr double kAway = 1.5;        // m/s along the heading: the redirected ball has left
constexpr double kAtAnAngle = 0.2;   // sine of the angle between the ball's path and the bar's normal
constexpr double kShiftShare = 0.5;  // of the bar's fit, the meeting point lies off its middle
constexpr double kMoveStep = 0.01;   // m along the ball's line a meeting point is moved by ...
constexpr int kMoveSteps = 200;      // ... at most this many times
}  // namespace

Step receive(const tiki_msg_RobotIntent& in, const Scene& sc) {
  Vec2 t{in.target.x, in.target.y};
  if (!in.has_redirect) return catch_ball(sc, t, true);
  Step st;
  const Vec2 bv = sc.ball_vel();
  const bool coming = bv.norm() > kBallComing && bv.dot(t - sc.ball()) > 0;
  if (coming) {
    const Vec2 u = bv.unit();
    t = sc.ball() + u * u.dot(t - sc.ball());  // on the ball's line: a pass a little off still meets it
  }
  const Vec2 goal{in.redirect_target.x, in.redirect_target.y};
  Vec2 n = (goal - t).norm() > 1e-6 ? (goal - t).unit() : Vec2{1, 0};
  // Where the robot may not stand (their defense area and its margin), the ball is met at the
  // nearest point of its line where it may rather than beside the line: a robot pushed off the
  // line would meet the ball with its hull.
  const auto their_area = sc.field.their_defense_area().grown(sc.spec().radius + sc.s.defense_margin);
  auto facing = [&](Vec2 at) { return (goal - at).norm() > 1e-6 ? (goal - at).unit() : n; };
  if (coming && their_area.contains(t - n * sc.at_bar())) {
    for (int i = 1; i <= kMoveSteps; ++i) {
      const Vec2 later = t + bv.unit() * (i * kMoveStep), earlier = t - bv.unit() * (i * kMoveStep);
      const Vec2 ok = !their_area.contains(later - facing(later) * sc.at_bar()) ? later
                      : !their_area.contains(earlier - facing(earlier) * sc.at_bar()) ? earlier
                                                                                      : t;
      if (ok.x != t.x || ok.y != t.y) {
        t = ok;
        n = facing(t);
        break;
      }
    }
  }
  // The ball meets the bar on the side it runs towards, by half what the bar takes off its middle:
  // coming in at an angle it then clears the near edge of a mouth the bar may sit in.
  const Vec2 side{-n.y, n.x};
  const double fit = std::max(0.0, sc.spec().dribbler_width / 2 - sc.s.ball.radius);
  const double across = bv.norm() > kBallComing ? side.dot(bv.unit()) : 0.0;
  const double shift = std::fabs(across) > kAtAnAngle ? std::copysign(kShiftShare * fit, across) : 0.0;
  st.drive.target = t - n * sc.at_bar() - side * shift;
  st.drive.heading = n.angle();
  st.drive.kick = tiki_msg_KICK_FLAT;
  st.drive.kick_speed = kicker_speed(kick_speed_for(in, sc.ball(), sc.s), n, false, sc);
  if (bv.dot(n) > kAway && (sc.ball() - sc.pos()).dot(n) > 0) {
    st.phase = tiki_msg_SKILL_KICKED;
  } else {
    st.phase = model::distance(sc.pos(), st.drive.target) < kThere ? tiki_msg_SKILL_RECEIVING
                                                                   : tiki_msg_SKILL_GOING;
  }
  return st;
}

}  // namespace tiki::skills
