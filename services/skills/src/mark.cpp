// MARK: between an opponent and the ball (MARK_PASS: the pass to it) or our goal (MARK_SHOT: its
// shot), at the gap the decider's point asks for, moving with the opponent (its velocity fed
// forward); a pass on its way to the opponent is caught on its line. DEFEND: on our defense area's line
// (the body kDefendGap outside it, never in: a defender touching the ball partly inside is a
// penalty), facing the ball; a shot whose path enters the area near the robot is blocked where it
// crosses the line, without giving way (giving way would lead into the area).
#include <algorithm>
#include <cmath>
#include <string>

#include "tiki/common/vec.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kThere = 0.03;       // m: in place
constexpr double kMarkGap = 0.3;      // m from the opponent when the intent's point does not say
constexpr double kMaxGap = 2.0;       // m: an intent point farther from the opponent is no gap
constexpr double kPassNear = 0.3;     // m: a ball whose line passes this near the opponent is a pass to it
constexpr double kGiveRoom = 0.8;     // m of gap in which a marker can give way to a pass it catches
constexpr double kDefendGap = 0.06;   // m between the body and our defense area
constexpr double kBlockReach = 0.8;   // m along the line a defender goes to block a shot

Step stand(Vec2 t, const Scene& sc) {
  Step st;
  st.drive.target = t;
  st.drive.heading = sc.facing_ball();
  st.phase = model::distance(sc.pos(), t) < kThere ? tiki_msg_SKILL_DONE : tiki_msg_SKILL_GOING;
  return st;
}

}  // namespace

Step mark(const tiki_msg_RobotIntent& in, const Scene& sc) {
  const tiki_msg_RobotState* o = sc.opponent(in.opponent_id);
  if (o == nullptr) {
    Step st;
    st.stop = true;
    st.note = "mark: opponent " + std::to_string(in.opponent_id) + " not seen";
    st.phase = tiki_msg_SKILL_GOING;
    return st;
  }
  const Vec2 seen = vec(o->pos), b = sc.ball(), bv = sc.ball_vel();
  const Vec2 op = seen;
  const Vec2 towards = in.mark_mode == tiki_msg_MARK_SHOT ? sc.field.our_goal() : b;
  const double asked = model::distance(vec(in.target), seen);
  const double gap = std::clamp(asked < kMaxGap ? asked : kMarkGap, 2 * sc.s.robot.radius + 0.05, kMaxGap);
  const Vec2 d = towards - op;
  const Vec2 t = op + (d.norm() > 1e-6 ? d.unit() : Vec2{-1, 0}) * std::min(gap, 0.5 * d.norm());
  // A pass to the opponent: its line passes near it, ahead of the ball.
  if (bv.norm() > kBallComing) {
    const Vec2 u = bv.unit();
    const double along = u.dot(seen - b);
    if (along > 0 && std::fabs(u.cross(seen - b)) < kPassNear) return catch_ball(sc, t, gap > kGiveRoom);
  }
  Step st = stand(t, sc);
  st.drive.target_vel = vec(o->vel);  // the mark point moves with the opponent
  return st;
}

Step defend(const tiki_msg_RobotIntent& in, const Scene& sc) {
  const auto line = sc.field.our_defense_area().grown(sc.s.robot.radius + kDefendGap);
  const Vec2 b = sc.ball(), v = sc.ball_vel();
  const Vec2 t = sc.field.out_of_defense_area(line, vec(in.target));
  if (const auto y_at_goal = sc.towards_our_goal(kBallComing)) {
    double s0 = 0, s1 = 0;
    const Vec2 u = v.unit();
    if (line.clip(b, u, model::distance(b, {sc.field.our_goal().x, *y_at_goal}), s0, s1) && s0 > 0) {
      const Vec2 cross = b + u * s0;  // where the shot crosses the defenders' line
      if (model::distance(cross, t) < kBlockReach) {
        Step st = catch_ball(sc, cross, false);
        st.drive.target = sc.field.out_of_defense_area(line, st.drive.target);
        return st;
      }
    }
  }
  return stand(t, sc);
}

}  // namespace tiki::skills
