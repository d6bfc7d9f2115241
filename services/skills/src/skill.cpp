#include "tiki/skills/skill.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/model/passing.hpp"

namespace tiki::skills {

const tiki_msg_RobotState* Scene::opponent(int id) const {
  for (const auto& r : view(world.theirs)) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

double Scene::facing_ball() const {
  const model::Vec2 to_ball = ball() - pos();
  return to_ball.norm() > 1e-3 ? to_ball.angle() : robot.orientation;
}

std::optional<double> Scene::towards_our_goal(double min_speed) const {
  constexpr double kPostMargin = 0.15;  // m beside a post a path still counts as at the goal
  const model::Vec2 b = ball(), v = ball_vel();
  const double goal_x = field.our_goal().x;
  if (v.x > -min_speed || b.x < goal_x) return std::nullopt;
  const double y = b.y + v.y * (goal_x - b.x) / v.x;
  if (std::fabs(y) > 0.5 * field.goal_width + kPostMargin) return std::nullopt;
  return y;
}

double kick_speed_for(const tiki_msg_RobotIntent& in, model::Vec2 ball, const Settings& s) {
  const double most = std::max(0.0, s.ball.max_speed - s.kick_speed_margin);
  if (in.kick_speed > 0) return std::min(in.kick_speed, most);
  if (in.kick_kind == tiki_msg_KICK_CHIP) {
    const double d = model::distance(ball, model::Vec2{in.target.x, in.target.y});
    return model::chip_speed(s.ball, d, s.robot.chip_elevation, 0.0, most).speed;
  }
  return most;
}

void RobotSkill::enter(tiki_msg_IntentKind kind, tiki_msg_SkillPhase phase, double now) {
  if (first_ || kind != kind_ || phase != phase_) t_phase_ = now;
  first_ = false;
  kind_ = kind;
  phase_ = phase;
}

Step RobotSkill::idle(tiki_msg_IntentKind kind, std::string note, tiki_msg_SkillPhase phase,
                     double now) {
  Step st;
  st.stop = true;
  st.phase = phase;
  st.note = std::move(note);
  enter(kind, phase, now);
  restart_ = true;  // the next live intent starts its skill afresh
  return st;
}

Step RobotSkill::step(const tiki_msg_RobotIntent& in, const Scene& sc) {
  const bool fresh = in.kind != kind_ || restart_;
  const tiki_msg_SkillPhase phase = fresh ? tiki_msg_SKILL_GOING : phase_;
  if (fresh) memory_ = {};
  restart_ = false;
  Step st;
  switch (in.kind) {
    case tiki_msg_INTENT_STOP: st.stop = true; break;
    case tiki_msg_INTENT_GO_TO: st = go_to(in, sc); break;
    case tiki_msg_INTENT_KICK: st = kick(in, sc, phase); break;
    case tiki_msg_INTENT_RECEIVE: st = receive(in, sc); break;
    case tiki_msg_INTENT_INTERCEPT: st = intercept(sc, memory_); break;
    case tiki_msg_INTENT_DRIBBLE_TO: st = carry(vec(in.target), sc, phase, false, memory_); break;
    case tiki_msg_INTENT_PLACE_BALL: st = carry(vec(in.target), sc, phase, true, memory_); break;
    case tiki_msg_INTENT_KEEP_GOAL: st = keep_goal(in, sc); break;
    case tiki_msg_INTENT_MARK: st = mark(in, sc); break;
    case tiki_msg_INTENT_DEFEND: st = defend(in, sc); break;
    case tiki_msg_INTENT_DRAG: st = drag(in, sc, memory_); break;
    default:
      st.stop = true;
      st.phase = tiki_msg_SKILL_REFUSED;
      st.note = "unknown intent kind";
      break;
  }
  // The intent's speed cap holds for every kind (STOP's 1.5 m/s reaches the keeper too).
  if (in.max_speed > 0) {
    st.drive.max_speed = st.drive.max_speed > 0 ? std::min(st.drive.max_speed, in.max_speed) : in.max_speed;
  }
  enter(in.kind, st.phase, sc.now);
  return st;
}

double kicker_speed(double ball_speed, model::Vec2 dir, bool chip, const Scene& sc) {
  constexpr double kLeast = 0.2;  // share of the ball speed the kicker is always asked (it fires)
  const double along = vec(sc.robot.vel).dot(dir);
  double asked = ball_speed - along;  // flat: the ball leaves at the kicker's speed plus the robot's
  if (chip) {
    // A chip's horizontal speed is the kicker's k cos(e) plus the robot's v, its flight time
    // 2 k sin(e) / g: it flies as far as the asked speed w does when (k c + v) k = w^2 c.
    const double c = std::cos(sc.spec().chip_elevation);
    asked = (-along + std::sqrt(along * along + 4 * c * c * ball_speed * ball_speed)) / (2 * c);
  }
  asked = std::max(kLeast * ball_speed, asked);
  return std::min({asked, chip ? sc.spec().kick_chip_max : sc.spec().kick_flat_max, sc.s.ball.max_speed});
}

}  // namespace tiki::skills
