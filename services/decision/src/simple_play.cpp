#include "tiki/decision/simple_play.hpp"

#include <iterator>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/model/rules.hpp"

namespace tiki::decision {

using model::Vec2;

namespace {

constexpr double kStopSpeed = model::rules::kStopMaxRobotSpeed - 0.3;     // m/s, with a margin
constexpr double kStopDistance = model::rules::kStopBallDistance + 0.15;  // m, with a margin

// Formation spots in our half, as fractions of the half-length and half-width (x < 0 is ours).
constexpr Vec2 kFormation[] = {{-0.55, 0.0},  {-0.55, 0.45},  {-0.55, -0.45}, {-0.25, 0.25},
                               {-0.25, -0.25}, {-0.25, 0.7}, {-0.25, -0.7},  {-0.8, 0.3},
                               {-0.8, -0.3},  {-0.1, 0.0},   {-0.1, 0.5},    {-0.1, -0.5},
                               {-0.4, 0.0},   {-0.4, 0.8},   {-0.4, -0.8},   {-0.7, 0.0}};

}  // namespace

std::vector<tiki_msg_RobotIntent> decide(const tiki_msg_WorldState& w,
                                         const tiki_msg_RefereeState* referee,
                                         const tiki_msg_PassCandidate* best_pass, const Settings& s,
                                         double now) {
  std::vector<tiki_msg_RobotIntent> out;
  const auto ours = view(w.ours);
  if (ours.empty()) return out;
  const Vec2 ball = vec(w.ball.pos);
  const tiki_msg_GameCommand cmd =
      referee ? referee->command
              : (s.play_without_referee ? tiki_msg_CMD_FORCE_START : tiki_msg_CMD_HALT);
  const bool halt = cmd == tiki_msg_CMD_HALT || cmd == tiki_msg_CMD_OUR_TIMEOUT ||
                    cmd == tiki_msg_CMD_THEIR_TIMEOUT;
  const bool stop = !halt && cmd != tiki_msg_CMD_NORMAL_START && cmd != tiki_msg_CMD_FORCE_START;
  const int goalie = referee ? referee->ours.goalie : -1;

  // The robot nearest the ball (not the keeper) goes for it.
  const tiki_msg_RobotState* chaser = nullptr;
  for (const auto& r : ours) {
    if (r.id == goalie) continue;
    if (chaser == nullptr || model::distance(vec(r.pos), ball) < model::distance(vec(chaser->pos), ball)) {
      chaser = &r;
    }
  }

  const double hl = s.field.length / 2, hw = s.field.width / 2;
  std::size_t spot = 0;
  for (const auto& r : ours) {
    tiki_msg_RobotIntent in{};
    in.robot_id = r.id;
    in.frame_id = w.frame_id;
    in.t_capture = w.t_capture;
    in.t_issued = now;
    set_str(in.decider, s.name);
    in.avoid_ball = stop;
    in.max_speed = stop ? kStopSpeed : 0.0;
    if (halt) {
      in.kind = tiki_msg_INTENT_STOP;
    } else if (r.id == goalie) {
      in.kind = tiki_msg_INTENT_KEEP_GOAL;
    } else if (&r == chaser) {
      if (stop) {
        // Wait between the ball and our goal, outside the stop circle.
        const Vec2 away = (Vec2{-hl, 0} - ball).unit();
        in.kind = tiki_msg_INTENT_GO_TO;
        in.target = msg(ball + away * kStopDistance);
      } else if (best_pass != nullptr) {  // play the best pass
        in.kind = tiki_msg_INTENT_KICK;
        in.target = best_pass->receive_point;
        in.kick_kind = best_pass->kind == tiki_msg_KICK_CHIP ? tiki_msg_KICK_CHIP : tiki_msg_KICK_FLAT;
        in.kick_speed = best_pass->kick_speed;
      } else {  // shoot at the goal's centre, as hard as allowed
        in.kind = tiki_msg_INTENT_KICK;
        in.target = msg(s.field.their_goal());
        in.kick_kind = tiki_msg_KICK_FLAT;
      }
    } else {
      Vec2 p = kFormation[spot++ % std::size(kFormation)];
      p = {p.x * hl, p.y * hw};
      if (stop && model::distance(p, ball) < kStopDistance) {
        p = ball + (p - ball).unit() * kStopDistance;
      }
      in.kind = tiki_msg_INTENT_GO_TO;
      in.target = msg(p);
    }
    out.push_back(in);
  }
  return out;
}

}  // namespace tiki::decision
