// RECEIVE: be at the point, facing the ball, dribbler on (RECEIVING); RECEIVED once the ball is
// at the front and no longer runs from the robot. Once the ball rolls towards the point, the
// robot meets it on its line (the point of the line nearest the one asked): a pass a little off
// still reaches the dribbler. A redirect receives too, for now (said so).
#include <cmath>

#include "tiki/skills/skill.hpp"

namespace tiki::skills {

namespace {
constexpr double kThere = 0.03;      // m from the receive point: in place
constexpr double kAtFront = 0.03;    // m beyond reach: the ball touches the dribbler
constexpr double kCaught = 1.0;      // m/s: ball speed relative to the robot when it counts as caught
constexpr double kRolling = 0.5;     // m/s: a ball this fast towards the point is on its way
}  // namespace

Step receive(const tiki_msg_RobotIntent& in, const Scene& sc) {
  Step st;
  model::Vec2 t{in.target.x, in.target.y};
  const model::Vec2 bv = sc.ball_vel();
  if (bv.norm() > kRolling && bv.dot(t - sc.ball()) > 0) {
    const model::Vec2 u = bv.unit();
    t = sc.ball() + u * u.dot(t - sc.ball());
  }
  const model::Vec2 to_ball = sc.ball() - sc.pos();
  st.drive.target = t;
  st.drive.heading = to_ball.norm() > 1e-3 ? to_ball.angle() : sc.robot.orientation;
  st.drive.dribbler = 1.0;
  const model::Vec2 rel = sc.ball_vel() - model::Vec2{sc.robot.vel.x, sc.robot.vel.y};
  if (sc.robot.has_ball || (to_ball.norm() < sc.reach() + kAtFront && rel.norm() < kCaught)) {
    st.phase = tiki_msg_SKILL_RECEIVED;
    st.drive.target = sc.pos();  // hold it where it is
  } else {
    st.phase = model::distance(sc.pos(), t) < kThere ? tiki_msg_SKILL_RECEIVING : tiki_msg_SKILL_GOING;
  }
  if (in.has_redirect) {
    st.simplified = true;
    st.note = "redirect: receives the ball, no one-touch yet";
  }
  return st;
}

}  // namespace tiki::skills
