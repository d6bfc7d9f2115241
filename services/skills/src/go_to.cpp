// GO_TO: to the pose at up to the speed cap, round the ball by the keep-off radius when asked;
// into our defense area only when the target lies in it (the keeper's spots).
#include <cmath>

#include "tiki/skills/path.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

namespace {
constexpr double kThere = 0.02;  // m: a pose this close is reached (DONE)
}

Step go_to(const tiki_msg_RobotIntent& in, const Scene& sc) {
  Step st;
  const model::Vec2 t{in.target.x, in.target.y};
  st.drive.target = t;
  st.drive.max_speed = in.max_speed;
  st.drive.dribbler = in.dribbler;
  // A target inside our defense area is the keeper's (the goal line at their penalty): only a
  // decider's keeper is sent there, and it may enter.
  st.drive.keeper = sc.field.our_defense_area().contains(t);
  if (in.avoid_ball) {
    const double body = in.keep_off_radius > 0 ? in.keep_off_radius : sc.s.stop_distance;
    st.drive.keep_off = body + sc.s.robot.radius + sc.s.keep_off_margin;
  }
  const model::Vec2 to_ball = sc.ball() - sc.pos();
  st.drive.heading = in.face_target || to_ball.norm() < 1e-3 ? (in.face_target ? in.target_orientation
                                                                                : sc.robot.orientation)
                                                             : to_ball.angle();
  st.phase = model::distance(sc.pos(), t) < kThere ? tiki_msg_SKILL_DONE : tiki_msg_SKILL_GOING;
  return st;
}

}  // namespace tiki::skills
