// KEEP_GOAL: on the line from our goal's centre to the ball, inside our defense area, facing the
// ball. Shots are not intercepted yet (said so).
#include <algorithm>

#include "tiki/skills/skill.hpp"

namespace tiki::skills {

namespace {
constexpr double kGuard = 0.5;   // m from the goal centre towards the ball
constexpr double kThere = 0.03;  // m: in place
}  // namespace

Step keep_goal(const tiki_msg_RobotIntent&, const Scene& sc) {
  Step st;
  const model::Vec2 g = sc.field.our_goal();
  model::Vec2 dir = sc.ball() - g;
  dir.x = std::max(dir.x, 0.05);  // a ball behind the goal line: stay in front of the goal
  const auto area = sc.field.our_defense_area().grown(-sc.s.robot.radius);
  model::Vec2 p = g + dir.unit() * kGuard;
  p = {std::clamp(p.x, area.min.x, area.max.x), std::clamp(p.y, area.min.y, area.max.y)};
  st.drive.target = p;
  st.drive.keeper = true;
  const model::Vec2 to_ball = sc.ball() - sc.pos();
  st.drive.heading = to_ball.norm() > 1e-3 ? to_ball.angle() : 0.0;
  st.phase = model::distance(sc.pos(), p) < kThere ? tiki_msg_SKILL_DONE : tiki_msg_SKILL_GOING;
  st.simplified = true;
  st.note = "keep_goal: on the ball-goal line, no shot interception yet";
  return st;
}

}  // namespace tiki::skills
