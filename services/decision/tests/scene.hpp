// Built world states and referee states for the decider's scenario tests.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/decision/decider.hpp"

namespace tiki::decision::testing {

inline constexpr double kRobotRadius = 0.09;  // m, the robots' (model/'s default)

struct Scene {
  dds::Sample<tiki_msg_WorldState> world{&tiki_msg_WorldState_desc};
  tiki_msg_RefereeState ref{};

  // Six robots of ours (0 the keeper), three of theirs, the ball at `ball`.
  explicit Scene(model::Vec2 ball = {1.0, 0.5}) {
    world->frame_id = 1;
    set_ball(ball);
    const model::Vec2 ours[] = {{-5.5, 0.0}, {-3.0, 1.0}, {-2.0, -1.0}, {-1.0, 2.0}, {0.6, 0.3}, {2.0, 2.0}};
    for (std::size_t id = 0; id < std::size(ours); ++id) add(world->ours, static_cast<int>(id), ours[id]);
    const model::Vec2 theirs[] = {{5.6, 0.1}, {3.0, -1.0}, {1.5, 1.5}};
    for (std::size_t id = 0; id < std::size(theirs); ++id) add(world->theirs, static_cast<int>(id), theirs[id]);
    ref.command = tiki_msg_CMD_STOP;
    ref.command_counter = 1;
    ref.ours.goalie = 0;
    ref.ours.max_allowed_bots = 11;
    ref.theirs.max_allowed_bots = 11;
    ref.next_command = tiki_msg_CMD_UNKNOWN;
  }
  template <class Seq>
  static void add(Seq& s, int id, model::Vec2 p) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {p.x, p.y};
    r.visible = true;
    push(s, r);
  }
  void set_ball(model::Vec2 p) {
    world->ball.pos = {p.x, p.y};
    world->ball.visible = true;
    world->ball.last_touched_by = -100;
  }
  model::Vec2 ball() const { return {world->ball.pos.x, world->ball.pos.y}; }
  void command(tiki_msg_GameCommand c) {
    ref.command = c;
    ++ref.command_counter;
  }
  Intents decide(Decider& d, const tiki_msg_PassCandidate* pass = nullptr) {
    ++world->frame_id;
    return d.decide(*world, &ref, pass, 1.0);
  }
};

inline const tiki_msg_RobotIntent& of(const Intents& v, int id) {
  for (const auto& i : v) {
    if (i.robot_id == id) return i;
  }
  throw std::runtime_error("no intent for robot " + std::to_string(id));
}

inline model::Vec2 target(const tiki_msg_RobotIntent& i) { return {i.target.x, i.target.y}; }

inline bool finite(const tiki_msg_RobotIntent& in) {
  for (double v : {in.target.x, in.target.y, in.target_orientation, in.max_speed, in.keep_off_radius,
                   in.dribbler, in.kick_speed, in.kick_not_before, in.ball_arrival_time,
                   in.redirect_target.x, in.redirect_target.y, in.t_capture, in.t_issued}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

inline int count(const Intents& v, tiki_msg_IntentKind k) {
  int n = 0;
  for (const auto& i : v) n += i.kind == k;
  return n;
}

}  // namespace tiki::decision::testing
