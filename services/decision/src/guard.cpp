// Every intent held to what the phase's rules ask, whichever play made it: a target that breaks
// a rule is moved to the nearest spot that keeps it (a few rounds, since moving out of one shape
// can lead into another), and a number that is not finite never leaves.
#include <algorithm>
#include <cmath>

#include "geometry.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/decision/decider.hpp"

namespace tiki::decision {

using model::Vec2;

namespace {

constexpr int kRounds = 3;
constexpr double kKeeperWatch = 0.2;  // m beyond the ball's circle where a keeper stops guarding

bool finite(const tiki_msg_RobotIntent& in) {
  for (double v : {in.target.x, in.target.y, in.target_orientation, in.max_speed, in.keep_off_radius,
                   in.dribbler, in.kick_speed, in.kick_not_before, in.ball_arrival_time,
                   in.redirect_target.x, in.redirect_target.y, in.t_capture, in.t_issued}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

bool touches_ball(tiki_msg_IntentKind k) {
  return k == tiki_msg_INTENT_KICK || k == tiki_msg_INTENT_RECEIVE || k == tiki_msg_INTENT_INTERCEPT ||
         k == tiki_msg_INTENT_DRIBBLE_TO || k == tiki_msg_INTENT_PLACE_BALL;
}

const tiki_msg_RobotState* robot(const Frame& f, int id) {
  for (const auto* r : f.players) {
    if (r->id == id) return r;
  }
  return nullptr;
}

}  // namespace

void guard(const Frame& f, Intents& intents, int special) {
  const Phase ph = f.game.phase;
  const Vec2 b = f.ball();
  const model::Field& field = f.s.field;
  const bool still = ph == Phase::Halted || ph == Phase::OurTimeout || ph == Phase::TheirTimeout;
  const bool keep_ball = ph != Phase::Running && !still;
  const bool kickoff = ph == Phase::OurKickoffPrepare || ph == Phase::TheirKickoffPrepare ||
                       ph == Phase::OurKickoff || ph == Phase::TheirKickoff;
  const bool lane = f.placing();
  const auto our_area = field.our_defense_area().grown(kRobotRadius + kMargin);
  const auto their_area =
      field.their_defense_area().grown(kRobotRadius + rules::kDefenseAreaMargin + kMargin);

  for (auto& in : intents) {
    const tiki_msg_RobotState* r = robot(f, in.robot_id);
    if (r == nullptr) continue;
    const Vec2 pos = vec(r->pos);
    if (!finite(in)) in = f.intent(*r, tiki_msg_INTENT_STOP);
    const bool keeper = r == f.keeper;
    const bool free = in.robot_id == special;  // the rules let it near the ball

    // Double touch: the robot that took our set piece leaves the ball to the others.
    if (ph == Phase::Running && in.robot_id == f.game.no_touch) {
      if (touches_ball(in.kind) || in.kind == tiki_msg_INTENT_STOP) {
        in = f.intent(*r, tiki_msg_INTENT_GO_TO);
        in.target = msg(b + (pos - b).unit() * kBallClear);
      }
      if (in.kind == tiki_msg_INTENT_GO_TO) {
        in.avoid_ball = true;
        in.keep_off_radius = std::max(in.keep_off_radius, kKeepOff);
      }
    }
    // The keeper's own skill does not keep off the ball: near it, it steps out of the circle.
    if (keep_ball && !free && keeper && in.kind == tiki_msg_INTENT_KEEP_GOAL &&
        model::distance(pos, b) < kBallClear + kKeeperWatch) {
      in = f.intent(*r, tiki_msg_INTENT_GO_TO);
      in.target = msg(out_of_circle(pos, b, kBallClear + kKeeperWatch));
    }
    const bool in_lane = lane && !free && model::distance_to_segment(pos, b, f.game.target) < kLaneClear;
    // Whatever it was told (the keeper its goal, an idle robot to stand), a robot in the lane leaves it.
    if (in_lane && in.kind != tiki_msg_INTENT_GO_TO) {
      in = f.intent(*r, tiki_msg_INTENT_GO_TO);
      in.target = msg(pos);
    }
    if (in.kind == tiki_msg_INTENT_GO_TO) {
      Vec2 t = vec(in.target);
      if (in_lane) t = out_of_stadium(pos, b, f.game.target, kLaneClear, field);  // out sideways first
      for (int round = 0; round < kRounds; ++round) {
        if (!keeper) t = field.out_of_defense_area(our_area, t);
        t = field.out_of_defense_area(their_area, t);
        if (kickoff && !free) {
          t.x = std::min(t.x, -(kRobotRadius + kMargin));
          t = out_of_circle(t, {0, 0}, kCentreCircleRadius + kRobotRadius + kMargin);
        }
        if (lane && !free) t = out_of_stadium(t, b, f.game.target, kLaneClear, field);
        if (keep_ball && !free) t = out_of_circle(t, b, kBallClear);
        t = on_floor(t, field);
      }
      in.target = msg(t);
    }
    if (keep_ball && !free) {
      in.avoid_ball = true;
      in.keep_off_radius = std::max(in.keep_off_radius, kKeepOff);
    }
    if (ph == Phase::Stopped) in.max_speed = in.max_speed > 0 ? std::min(in.max_speed, kStopSpeed) : kStopSpeed;
  }
}

}  // namespace tiki::decision
