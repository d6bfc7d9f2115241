// RECEIVE: be at the point, facing the ball, dribbler on (RECEIVING); RECEIVED once the ball is
// at the front and no longer runs from the robot. Once the ball rolls towards the point, the
// robot meets it on its line (the point of the line nearest the one asked): a pass a little off
// still reaches the dribbler.
// With a redirect target, one touch: the robot stands with its front on the ball's line, facing
// the target, the kicker armed; the kicker sends the ball along the heading the moment it touches
// (KICKED once it runs towards the target).
#include <cmath>

#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kThere = 0.03;      // m from the receive point: in place
constexpr double kAtFront = 0.03;    // m beyond reach: the ball touches the dribbler
constexpr double kCaught = 1.0;      // m/s: ball speed relative to the robot when it counts as caught
constexpr double kRolling = 0.5;     // m/s: a ball this fast towards the point is on its way
constexpr double kAway = 1.5;        // m/s along the heading: the redirected ball has left
}  // namespace

Step receive(const tiki_msg_RobotIntent& in, const Scene& sc) {
  Step st;
  Vec2 t{in.target.x, in.target.y};
  const Vec2 bv = sc.ball_vel();
  if (bv.norm() > kRolling && bv.dot(t - sc.ball()) > 0) {
    const Vec2 u = bv.unit();
    t = sc.ball() + u * u.dot(t - sc.ball());
  }
  const Vec2 to_ball = sc.ball() - sc.pos();
  if (in.has_redirect) {
    const Vec2 goal{in.redirect_target.x, in.redirect_target.y};
    const Vec2 n = (goal - t).norm() > 1e-6 ? (goal - t).unit() : Vec2{1, 0};
    st.drive.target = t - n * sc.reach();  // the ball meets the middle of the front
    st.drive.heading = n.angle();
    st.drive.kick = tiki_msg_KICK_FLAT;
    st.drive.kick_speed = kick_speed_for(in, sc.ball(), sc.s);
    if (bv.dot(n) > kAway && to_ball.dot(n) > 0) {
      st.phase = tiki_msg_SKILL_KICKED;
    } else {
      st.phase = model::distance(sc.pos(), st.drive.target) < kThere ? tiki_msg_SKILL_RECEIVING
                                                                     : tiki_msg_SKILL_GOING;
    }
    return st;
  }
  st.drive.target = t;
  st.drive.heading = to_ball.norm() > 1e-3 ? to_ball.angle() : sc.robot.orientation;
  st.drive.dribbler = 1.0;
  const Vec2 rel = sc.ball_vel() - Vec2{sc.robot.vel.x, sc.robot.vel.y};
  if (sc.robot.has_ball || (to_ball.norm() < sc.reach() + kAtFront && rel.norm() < kCaught)) {
    st.phase = tiki_msg_SKILL_RECEIVED;
    st.drive.target = sc.pos();  // hold it where it is
  } else {
    st.phase = model::distance(sc.pos(), t) < kThere ? tiki_msg_SKILL_RECEIVING : tiki_msg_SKILL_GOING;
  }
  return st;
}

}  // namespace tiki::skills
