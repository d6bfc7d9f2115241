#include "tiki/skills/check.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tiki/common/seq.hpp"

namespace tiki::skills {

namespace {

bool uses_target(tiki_msg_IntentKind k) {
  switch (k) {
    case tiki_msg_INTENT_GO_TO: case tiki_msg_INTENT_KICK: case tiki_msg_INTENT_RECEIVE:
    case tiki_msg_INTENT_DRIBBLE_TO: case tiki_msg_INTENT_PLACE_BALL: case tiki_msg_INTENT_DEFEND:
    case tiki_msg_INTENT_DRAG:
      return true;
    default:
      return false;
  }
}

}  // namespace

Checked check_intent(tiki_msg_RobotIntent& in, const model::Field& field, const Settings& s,
                     BadInput& bad) {
  auto refuse = [&](const char* kind, std::string detail) {
    detail = fmt::format("robot {} from {}: {}", in.robot_id, str(in.decider), detail);
    bad.drop(kind, detail);
    return Checked{false, fmt::format("{}: {}", kind, detail)};
  };
  if (in.robot_id >= model::kMaxRobotsPerTeam) return refuse("unknown_robot", "no such robot id");
  if (in.kind < tiki_msg_INTENT_STOP || in.kind > tiki_msg_INTENT_DRAG) {
    return refuse("unknown_kind", fmt::format("intent kind {}", static_cast<int>(in.kind)));
  }
  for (double v : {in.target.x, in.target.y, in.target_orientation, in.max_speed, in.keep_off_radius,
                   in.dribbler, in.kick_speed, in.kick_not_before, in.ball_arrival_time,
                   in.redirect_target.x, in.redirect_target.y, in.t_capture, in.t_issued}) {
    if (!std::isfinite(v)) return refuse("non_finite", "a number is not finite");
  }
  if (in.max_speed < 0 || in.keep_off_radius < 0 || in.kick_speed < 0) {
    return refuse("out_of_range", "a negative speed or radius");
  }
  if ((in.kind == tiki_msg_INTENT_MARK || in.kind == tiki_msg_INTENT_DRAG) &&
      in.opponent_id >= model::kMaxRobotsPerTeam) {
    return refuse("unknown_robot", fmt::format("no opponent id {}", in.opponent_id));
  }
  if (in.kind == tiki_msg_INTENT_MARK && in.mark_mode != tiki_msg_MARK_PASS &&
      in.mark_mode != tiki_msg_MARK_SHOT) {
    return refuse("out_of_range", "unknown mark mode");
  }
  const auto floor = field.playing_area().grown(field.boundary);  // a target may lie on the floor
  if (uses_target(in.kind) && !floor.contains({in.target.x, in.target.y})) {
    return refuse("outside_field", fmt::format("target ({:.2f}, {:.2f}) m", in.target.x, in.target.y));
  }
  if (in.kind == tiki_msg_INTENT_RECEIVE && in.has_redirect &&
      !floor.contains({in.redirect_target.x, in.redirect_target.y})) {
    return refuse("outside_field", "redirect target");
  }
  Checked c;
  if (in.kick_speed > s.ball.max_speed) {
    c.note = fmt::format("kick_speed_clamped: {:.2f} m/s to {:.2f}", in.kick_speed, s.ball.max_speed);
    bad.drop("kick_speed_clamped", fmt::format("robot {} from {}: {}", in.robot_id, str(in.decider), c.note));
    in.kick_speed = s.ball.max_speed;
  }
  if (in.dribbler < 0 || in.dribbler > 1) {
    bad.drop("dribbler_clamped", fmt::format("robot {}: dribbler {:.2f}", in.robot_id, in.dribbler));
    in.dribbler = std::clamp(in.dribbler, 0.0, 1.0);
  }
  return c;
}

}  // namespace tiki::skills
