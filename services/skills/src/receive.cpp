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
}  // namespace

Step receive(const tiki_msg_RobotIntent& in, const Scene& sc) {
  Vec2 t{in.target.x, in.target.y};
  if (!in.has_redirect) return catch_ball(sc, t, true);
  Step st;
  const Vec2 bv = sc.ball_vel();
  if (bv.norm() > kBallComing && bv.dot(t - sc.ball()) > 0) {
    const Vec2 u = bv.unit();
    t = sc.ball() + u * u.dot(t - sc.ball());  // on the ball's line: a pass a little off still meets it
  }
  const Vec2 goal{in.redirect_target.x, in.redirect_target.y};
  const Vec2 n = (goal - t).norm() > 1e-6 ? (goal - t).unit() : Vec2{1, 0};
  st.drive.target = t - n * sc.at_bar();  // the ball meets the middle of the bar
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
