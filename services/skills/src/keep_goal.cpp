// KEEP_GOAL: on the line from our goal's centre to the ball, inside our defense area, facing the
// ball. A ball on its way into our goal (its line crosses the goal mouth and it rolls far enough
// to reach our defense area) is saved: the keeper goes to the point of the ball's path nearest to
// it, between where the path enters the area and the goal line, facing the ball with the dribbler
// on (RECEIVING), so the ball meets its front and stays there for the clearance.
#include <algorithm>
#include <cmath>
#include <optional>

#include "tiki/model/ball_flat.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kGuard = 0.5;       // m from the goal centre towards the ball
constexpr double kThere = 0.03;      // m: in place
constexpr double kShotSpeed = 0.3;   // m/s towards our goal line: slower is no shot
constexpr double kLineGap = 0.02;    // m the keeper's body keeps in front of the goal line

// Where the keeper meets a ball on its way into our goal, if it is.
std::optional<Vec2> save_point(const Scene& sc) {
  const Vec2 b = sc.ball(), v = sc.ball_vel();
  const double goal_x = sc.field.our_goal().x;
  if (!sc.towards_our_goal(kShotSpeed)) return std::nullopt;
  // Judged as rolling (the farther of the ball's two ways to slow down): does it reach our area?
  const auto ball = model::FlatBall::from_state(sc.s.ball, b, v, v.norm());
  const double line_x = goal_x + sc.s.robot.radius + kLineGap;
  const double len = (line_x - b.x) / ball.dir.x;  // along the path to the keeper's last spot
  double s0 = 0, s1 = 0;
  if (len <= 0 || !sc.field.our_defense_area().clip(b, ball.dir, len, s0, s1)) return std::nullopt;
  if (ball.s_stop < s0) return std::nullopt;  // it stops short of the area
  const double s = std::clamp(ball.dir.dot(sc.pos() - b), s0, std::min(len, ball.s_stop));
  return b + ball.dir * s;
}

}  // namespace

Step keep_goal(const tiki_msg_RobotIntent&, const Scene& sc) {
  Step st;
  st.drive.keeper = true;
  const model::Vec2 to_ball = sc.ball() - sc.pos();
  st.drive.heading = to_ball.norm() > 1e-3 ? to_ball.angle() : 0.0;
  if (const auto save = save_point(sc)) {
    st.drive.target = *save;
    st.drive.dribbler = 1.0;
    st.phase = tiki_msg_SKILL_RECEIVING;
    st.note = "keep_goal: saving a ball on its way into our goal";
    return st;
  }
  const model::Vec2 g = sc.field.our_goal();
  model::Vec2 dir = sc.ball() - g;
  dir.x = std::max(dir.x, 0.05);  // a ball behind the goal line: stay in front of the goal
  const auto area = sc.field.our_defense_area().grown(-sc.s.robot.radius);
  model::Vec2 p = g + dir.unit() * kGuard;
  p = {std::clamp(p.x, area.min.x, area.max.x), std::clamp(p.y, area.min.y, area.max.y)};
  st.drive.target = p;
  st.phase = model::distance(sc.pos(), p) < kThere ? tiki_msg_SKILL_DONE : tiki_msg_SKILL_GOING;
  return st;
}

}  // namespace tiki::skills
