// The first decider: the robot nearest the ball kicks it (to the best pass's receive point when
// the pass search has one, else at the goal's centre), the keeper guards the goal, the others take
// a formation; HALT stops everyone and STOP keeps everyone 0.5 m off the ball at 1.5 m/s.
// The paper's strategy replaces it; the intents it writes are the same.
#pragma once

#include <string>
#include <vector>

#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"

namespace tiki::decision {

struct Settings {
  std::string name = "decision";   // written into every intent (which decider owns the robot)
  bool play_without_referee = false;  // before any referee packet: play (true) or halt (false)
  model::Field field = model::Field::division_a();  // the vision's, once its geometry arrives
};

// Intents for every robot of ours in the world state. best_pass (may be null): the pass search's
// best pass for this state; the robot at the ball plays it.
std::vector<tiki_msg_RobotIntent> decide(const tiki_msg_WorldState& world,
                                         const tiki_msg_RefereeState* referee,
                                         const tiki_msg_PassCandidate* best_pass, const Settings& s,
                                         double now);

}  // namespace tiki::decision
