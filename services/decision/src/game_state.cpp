#include "tiki/decision/game_state.hpp"

#include <algorithm>

#include "tiki/common/vec.hpp"
#include "tiki/model/rules.hpp"

namespace tiki::decision {

namespace {

constexpr int kUnknownToucher = -100;  // world/state's last_touched_by when nobody is known

// The phase a command gives before its ball is in play.
Phase phase_of(tiki_msg_GameCommand cmd, tiki_msg_GameCommand before) {
  switch (cmd) {
    case tiki_msg_CMD_HALT: return Phase::Halted;
    case tiki_msg_CMD_NORMAL_START:
      switch (before) {
        case tiki_msg_CMD_OUR_KICKOFF_PREPARE: return Phase::OurKickoff;
        case tiki_msg_CMD_THEIR_KICKOFF_PREPARE: return Phase::TheirKickoff;
        case tiki_msg_CMD_OUR_PENALTY_PREPARE: return Phase::OurPenalty;
        case tiki_msg_CMD_THEIR_PENALTY_PREPARE: return Phase::TheirPenalty;
        default: return Phase::Running;
      }
    case tiki_msg_CMD_FORCE_START: return Phase::Running;
    case tiki_msg_CMD_OUR_KICKOFF_PREPARE: return Phase::OurKickoffPrepare;
    case tiki_msg_CMD_THEIR_KICKOFF_PREPARE: return Phase::TheirKickoffPrepare;
    case tiki_msg_CMD_OUR_PENALTY_PREPARE: return Phase::OurPenaltyPrepare;
    case tiki_msg_CMD_THEIR_PENALTY_PREPARE: return Phase::TheirPenaltyPrepare;
    case tiki_msg_CMD_OUR_DIRECT_FREE: case tiki_msg_CMD_OUR_INDIRECT_FREE: return Phase::OurFreeKick;
    case tiki_msg_CMD_THEIR_DIRECT_FREE: case tiki_msg_CMD_THEIR_INDIRECT_FREE:
      return Phase::TheirFreeKick;
    case tiki_msg_CMD_OUR_TIMEOUT: return Phase::OurTimeout;
    case tiki_msg_CMD_THEIR_TIMEOUT: return Phase::TheirTimeout;
    case tiki_msg_CMD_OUR_BALL_PLACEMENT: return Phase::OurPlacement;
    case tiki_msg_CMD_THEIR_BALL_PLACEMENT: return Phase::TheirPlacement;
    default: return Phase::Stopped;  // STOP, the old GOAL commands, unknown: the safe one
  }
}

// Set pieces whose ball is in play once it moved.
bool ends_when_moved(Phase p) {
  switch (p) {
    case Phase::OurKickoff: case Phase::TheirKickoff: case Phase::OurFreeKick:
    case Phase::TheirFreeKick: case Phase::OurPenalty: case Phase::TheirPenalty:
      return true;
    default:
      return false;
  }
}

bool ours(Phase p) {
  return p == Phase::OurKickoff || p == Phase::OurFreeKick || p == Phase::OurPenalty;
}

}  // namespace

const char* name(Phase p) {
  switch (p) {
    case Phase::Halted: return "halted";
    case Phase::Stopped: return "stopped";
    case Phase::OurKickoffPrepare: return "our kickoff prepare";
    case Phase::TheirKickoffPrepare: return "their kickoff prepare";
    case Phase::OurKickoff: return "our kickoff";
    case Phase::TheirKickoff: return "their kickoff";
    case Phase::OurFreeKick: return "our free kick";
    case Phase::TheirFreeKick: return "their free kick";
    case Phase::OurPenaltyPrepare: return "our penalty prepare";
    case Phase::TheirPenaltyPrepare: return "their penalty prepare";
    case Phase::OurPenalty: return "our penalty";
    case Phase::TheirPenalty: return "their penalty";
    case Phase::OurPlacement: return "our ball placement";
    case Phase::TheirPlacement: return "their ball placement";
    case Phase::OurTimeout: return "our timeout";
    case Phase::TheirTimeout: return "their timeout";
    case Phase::Running: return "running";
  }
  return "?";
}

GameState GameTracker::update(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                              bool play_without_referee) {
  GameState g;
  const model::Vec2 ball = vec(world.ball.pos);
  if (referee == nullptr) {
    g.phase = play_without_referee ? Phase::Running : Phase::Halted;
    return g;
  }
  if (!have_ || referee->command_counter != counter_ || referee->command != command_) {
    before_ = have_ ? command_ : tiki_msg_CMD_UNKNOWN;
    have_ = true;
    counter_ = referee->command_counter;
    command_ = referee->command;
    ball_at_command_ = ball;
    in_play_ = false;
    kicker_ = -1;
    no_touch_ = -1;  // a new command stops the game: the double-touch ban ends
  }
  const Phase set = phase_of(command_, before_);
  if (ends_when_moved(set) && !in_play_ &&
      model::distance(ball, ball_at_command_) >= model::rules::kInPlayDistance) {
    in_play_ = true;
    ours_set_piece_ = ours(set);
    touch_at_kick_ = world.ball.last_touched_by;
    if (ours_set_piece_) no_touch_ = touch_at_kick_ >= 0 ? touch_at_kick_ : kicker_;
  }
  // Another robot's touch lifts the ban.
  const int touch = world.ball.last_touched_by;
  if (no_touch_ >= 0 && touch != kUnknownToucher && touch != no_touch_ && touch != touch_at_kick_) {
    no_touch_ = -1;
  }
  g.phase = ends_when_moved(set) && in_play_ ? Phase::Running : set;
  g.goalie = referee->ours.goalie;
  g.max_robots = std::min<std::uint32_t>(referee->ours.max_allowed_bots, tiki_msg_MAX_ROBOTS_PER_TEAM);
  if (referee->has_designated_position) {
    const model::Vec2 p = vec(referee->designated_position);
    g.has_target = true;
    g.target = world.flipped ? -p : p;  // league coordinates into ours (the world's flip)
  }
  g.force_start_next = referee->next_command == tiki_msg_CMD_FORCE_START;
  g.action_time_left = referee->current_action_time_remaining;
  g.set_ball = ball_at_command_;
  g.no_touch = no_touch_;
  return g;
}

}  // namespace tiki::decision
