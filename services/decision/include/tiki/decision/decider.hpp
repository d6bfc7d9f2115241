// A decider: the referee's state read into a phase (game_state.hpp), the robots we may field
// picked (the others leave at the touch line by the halfway line), the set play for the phase
// (set_plays.cpp) or, while the ball is in play, the decider's own play; then every intent is
// held to the phase's rules (guard.cpp). Deciders differ in their Play only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tiki/decision/debug.hpp"
#include "tiki/decision/game_state.hpp"
#include "tiki/decision/maps.hpp"
#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"

namespace tiki::decision {

struct Settings {
  std::string name = "decision";      // written into every intent (which decider owns the robot)
  bool play_without_referee = false;  // before any referee packet: play (true) or halt (false)
  model::Field field = model::Field::division_a();  // the vision's, once its geometry arrives
};

using Intents = std::vector<tiki_msg_RobotIntent>;

// Where a set piece's kicker sends the ball.
struct Kick {
  model::Vec2 target;
  tiki_msg_KickKind kind = tiki_msg_KICK_FLAT;
  double speed = 0;  // m/s; 0: the skill's choice (flat at the limit)
  double not_before = 0;       // s: the earliest kick (the free kick's timing); 0: at once
  int receiver = -1;           // our robot the ball goes to (a pass), -1: none (a shot)
  double ball_arrival = 0;     // s: when the ball should reach the receiver at target
};

// One frame as every play sees it.
struct Frame {
  const tiki_msg_WorldState& world;
  const GameState& game;
  const Settings& s;
  const tiki_msg_PassCandidate* best_pass;       // the pass search's best, may be null
  double now;
  std::vector<const tiki_msg_RobotState*> players;  // ours on the field this frame, keeper too
  const tiki_msg_RobotState* keeper = nullptr;      // among the players, null when not there
  const Maps* maps = nullptr;                       // the searches' maps, when the process has them

  model::Vec2 ball() const { return {world.ball.pos.x, world.ball.pos.y}; }
  // An intent of this kind for robot r, stamped with the frame and the decider's name.
  tiki_msg_RobotIntent intent(const tiki_msg_RobotState& r, tiki_msg_IntentKind kind) const;
  // The player nearest p, the keeper and robot `except` left out; null when none.
  const tiki_msg_RobotState* nearest(model::Vec2 p, int except = -1) const;
  // A ball nearly at rest in our defense area: the keeper's alone to kick (nobody else may touch
  // it there, and the keeper may not hold it). False without a keeper free to touch it.
  bool keeper_ball() const;
  // A ball placement with its designated position: the lane from the ball to it is kept clear.
  bool placing() const;
};

// What a decider brings to the set plays.
class Play {
 public:
  virtual ~Play() = default;
  // Called first in every frame, whatever the phase (a play's per-frame analysis).
  virtual void observe(const Frame&) {}
  // One intent per player while the ball is in play. game.no_touch (if >= 0) took the set piece
  // and must not touch the ball before another robot did (the guard holds it off anyway).
  virtual Intents running(const Frame& f) = 0;
  // n spots (our frame) for the robots without a set-play role.
  virtual std::vector<model::Vec2> formation(const Frame& f, std::size_t n) const = 0;
  // Where the kicker of our kickoff or free kick sends the ball.
  virtual Kick set_piece_kick(const Frame& f) const = 0;
  // What the play decided this frame (roles, choice, maps), null when it keeps no account.
  virtual const Debug* debug() const { return nullptr; }
};

class Decider {
 public:
  Decider(Settings s, std::unique_ptr<Play> play);
  // Intents for every robot of ours in the world state (players and those sent off).
  Intents decide(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                 const tiki_msg_PassCandidate* best_pass, double now);
  // The same with every map the process has (the pass map's best flat, else chip, as best_pass).
  Intents decide(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                 const Maps& maps, double now);
  Settings& settings() { return s_; }
  const GameState& game() const { return game_; }
  // The last decision's account: the play's, with every robot's role (from its intent where the
  // play gave none) and the phase.
  const Debug& debug() const { return debug_; }

 private:
  Settings s_;
  std::unique_ptr<Play> play_;
  GameTracker tracker_;
  GameState game_;
  int placer_ = -1;  // our ball placement's robot, kept while it is a player
  std::vector<int> leaving_;  // the robots sent off last frame: they keep going (no swapping)
  Debug debug_;

  Intents decide(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                 const tiki_msg_PassCandidate* best_pass, const Maps* maps, double now);
};

// The set play for a phase other than Running: one intent per player. `placer`: the robot
// placing the ball (in and out: kept from frame to frame); `special` (out): the robot the rules
// let near the ball (our kicker or placer), -1 for none.
Intents set_play(const Frame& f, const Play& play, GameTracker& tracker, int& placer, int& special);
// Holds every intent to the phase's rules: the ball's distance, STOP's speed, the kickoff's half
// and centre circle, the defense areas, the placement lane, the double-touch ban, finite
// numbers. `special`: the robot the rules let near the ball (kicker, placer), -1 for none.
void guard(const Frame& f, Intents& intents, int special);
// The spot where a robot sent off the field waits (off the touch line, by the halfway line, clear
// of the ball and of a placement's lane); `index`: the how-manieth robot sent off.
model::Vec2 exit_spot(const Frame& f, model::Vec2 from, std::size_t index);

}  // namespace tiki::decision
