// Catching a rolling ball, for every skill that ends with the ball at the dribbler (RECEIVE,
// INTERCEPT, a marker or defender blocking): meet the ball on its line, facing it, dribbler on,
// and give way as it comes. The dribbler holds only a ball that meets the front slower than its
// catch speed; a 4 m/s pass from 3 m arrives at about 3.7 m/s, so the robot backs off along the
// ball's line, speeding up within its limits, to be moving away at the ball's speed less kMeet
// when they touch.
#include <algorithm>
#include <cmath>

#include "tiki/common/vec.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kThere = 0.03;      // m from the meeting point: in place
constexpr double kAtFront = 0.03;    // m beyond the bar: the ball touches the dribbler
constexpr double kCaught = 1.0;      // m/s: ball speed relative to the robot when it counts as caught
constexpr double kMeet = 1.3;        // m/s the ball closes on the front at contact (just under the
                                     // catch speed: the less the robot gives way, the nearer it stays)
constexpr double kGiveAccel = 0.7;   // share of the robot's acceleration it backs off with
constexpr double kRoom = 0.3;        // m of field behind the robot it needs to give way
}  // namespace

bool caught(const Scene& sc) {
  const Vec2 rel = sc.ball_vel() - vec(sc.robot.vel);
  return sc.robot.has_ball ||
         (model::distance(sc.ball(), sc.pos()) < sc.at_bar() + kAtFront && rel.norm() < kCaught);
}

Step catch_ball(const Scene& sc, Vec2 near, bool give_way) {
  Step st;
  const Vec2 b = sc.ball(), bv = sc.ball_vel(), p = sc.pos();
  st.drive.heading = sc.facing_ball();
  st.drive.dribbler = 1.0;
  if (caught(sc)) {
    st.phase = tiki_msg_SKILL_RECEIVED;
    st.drive.target = p;  // hold it where it is (braking within the dribbler's grip)
    return st;
  }
  Vec2 t = near;
  const bool coming = bv.norm() > kBallComing && bv.dot(near - b) > 0;
  if (coming) {
    const Vec2 u = bv.unit();
    t = b + u * std::max(0.0, u.dot(near - b));  // the point of the ball's line nearest `near`
    // Give way: the speed the robot should move along u now, to be at the ball's arrival speed
    // less kMeet when the gap between ball and front closes.
    const auto ball = model::FlatBall::from_state(sc.s.ball, b, bv, bv.norm());
    const double gap = std::max(0.0, u.dot(p - b) - sc.at_bar());
    const double arrive = ball.speed(ball.time_at_distance(gap));
    const double away = std::max(0.0, u.dot(vec(sc.robot.vel)));
    const double closing = std::max(0.1, bv.norm() - away);
    const double give = std::max(0.0, arrive - kMeet - kGiveAccel * sc.s.robot.max_accel * gap / closing);
    // On its line, ahead of it, with room to give way inside the field (not over a line with it).
    const bool room = sc.field.playing_area().grown(-sc.reach()).contains(p + u * kRoom);
    if (give_way && give > 0 && room && std::fabs(u.cross(p - b)) < sc.reach() && u.dot(p - b) > 0) {
      st.drive.target = b + u * u.dot(p - b);  // onto the line where it is ...
      st.drive.target_vel = u * give;          // ... moving away along it at the speed it should have now
      st.drive.heading = (-u).angle();         // the bar square to the ball's path
      st.drive.at_ball = true;                 // (not planned round a robot passing behind ...
      st.drive.line = u;                       // ... nor pushed off the line by it)
      st.phase = tiki_msg_SKILL_RECEIVING;
      return st;
    }
  }
  st.drive.target = t;
  st.phase = model::distance(p, t) < kThere ? tiki_msg_SKILL_RECEIVING : tiki_msg_SKILL_GOING;
  return st;
}

}  // namespace tiki::skills
