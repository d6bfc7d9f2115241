// What the referee's command means for us this frame. The game controller keeps a set piece's
// command (a free kick, a kickoff's NORMAL_START) after the kick; a team itself decides that the
// ball is in play once it moved 0.05 m from where it lay when the command came. The tracker
// remembers that spot, the command before a NORMAL_START (kickoff or penalty), and which of our
// robots took a set piece (it must not touch the ball again before another robot did).
#pragma once

#include <cstdint>
#include <limits>

#include "tiki/idl/topics.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::decision {

enum class Phase {
  Halted,               // HALT (and before any referee)
  Stopped,              // STOP: 1.5 m/s, 0.5 m from the ball
  OurKickoffPrepare, TheirKickoffPrepare,
  OurKickoff, TheirKickoff,      // after NORMAL_START, until the ball moved
  OurFreeKick, TheirFreeKick,    // direct or indirect, until the ball moved
  OurPenaltyPrepare, TheirPenaltyPrepare,
  OurPenalty, TheirPenalty,      // after NORMAL_START, until the ball moved
  OurPlacement, TheirPlacement,
  OurTimeout, TheirTimeout,
  Running                        // normal or force start, or a set piece whose ball moved
};

const char* name(Phase p);

struct GameState {
  Phase phase = Phase::Halted;
  int goalie = -1;                 // our keeper's id, -1 unknown
  std::uint32_t max_robots = 16;   // robots we may field (fewer with yellow and red cards)
  bool has_target = false;         // placement: the designated position ...
  model::Vec2 target;              // ... in our frame (m)
  bool force_start_next = false;   // placement: a force start follows (0.5 m clearance)
  double action_time_left = std::numeric_limits<double>::infinity();  // s for the set piece
  model::Vec2 set_ball;            // where the ball lay when the command came (our frame)
  int no_touch = -1;               // our robot that must not touch the ball (double touch)
};

class GameTracker {
 public:
  // This frame's state. referee null: no referee yet (halted, or running when asked to play).
  GameState update(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                   bool play_without_referee);
  // The robot the set play chose as its kicker (the fallback when the world model cannot say
  // who touched the ball last).
  void set_kicker(int id) { kicker_ = id; }

 private:
  bool have_ = false;
  std::uint32_t counter_ = 0;
  tiki_msg_GameCommand command_ = tiki_msg_CMD_UNKNOWN;
  tiki_msg_GameCommand before_ = tiki_msg_CMD_UNKNOWN;  // the command before command_
  model::Vec2 ball_at_command_;
  bool in_play_ = false;     // this command's set piece was taken
  int kicker_ = -1;
  int no_touch_ = -1;
  int touch_at_kick_ = -1;   // last_touched_by when the ball came into play
  bool ours_set_piece_ = false;
};

}  // namespace tiki::decision
