// One world state in, one command per robot of ours out, at once: each computed with the newest
// intent for that robot (a stop without one) and stamped with the state's frame, its capture time
// and the number of commands in the set, so that the radio can send as soon as it has them all.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tiki/idl/topics.hpp"
#include "tiki/skills/motion.hpp"

namespace tiki::skills {

class FrameCommands {
 public:
  explicit FrameCommands(Motion& motion) : motion_(motion) {}

  // Keeps the newest intent per robot; false for a robot id no team has (dropped).
  bool set_intent(const tiki_msg_RobotIntent& intent);
  // The decider of the newest intent ("" before any).
  const std::string& decider() const { return decider_; }

  // The commands for every robot of ours in the state (ids beyond the team's bound are left out).
  std::vector<tiki_msg_RobotCommand> on_world(const tiki_msg_WorldState& world, double now);

 private:
  Motion& motion_;
  std::array<std::optional<tiki_msg_RobotIntent>, model::kMaxRobotsPerTeam> intent_{};
  std::array<double, model::kMaxRobotsPerTeam> last_sent_{};
  std::string decider_;
};

}  // namespace tiki::skills
