// One world state in, one command and one skill state per robot of ours out, at once: each
// computed with the newest checked intent for that robot (a stop without one, or when it or the
// world state is stale) and stamped with the state's frame, its capture time and the number of
// commands in the set, so that the radio can send as soon as it has them all. Every command is
// checked last (finite, within the robot's and the ball's limits): an unsafe one becomes a stop.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"
#include "tiki/skills/motion.hpp"
#include "tiki/skills/settings.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

class FrameCommands {
 public:
  explicit FrameCommands(const Settings& s) : s_(s), motion_(s) {}

  // Checks and keeps the newest intent per robot; false when it was refused (counted; the robot
  // stops and its skill state says why). A clamped intent is kept, clamped.
  bool set_intent(const tiki_msg_RobotIntent& intent);
  // The decider of the newest intent ("" before any).
  const std::string& decider() const { return decider_; }
  // The field targets are checked against (the vision geometry's; Division A before it).
  void set_field(const model::Field& f) { field_ = f; }
  const model::Field& field() const { return field_; }
  // Our keeper (the referee's goalie id; -1 before the referee speaks): the one robot whose kick
  // may take it into our defense area.
  void set_keeper(int id) { keeper_ = id; }

  struct Out {
    std::vector<tiki_msg_RobotCommand> commands;
    std::vector<tiki_msg_SkillState> states;
  };
  // The commands and skill states for every robot of ours in the state (ids beyond the team's
  // bound are left out).
  Out on_world(const tiki_msg_WorldState& world, double now);

  const BadInput& bad_input() const { return bad_; }

 private:
  struct PerRobot {
    std::optional<tiki_msg_RobotIntent> intent;
    std::string refused;  // why the newest intent was refused ("" when it was not)
    RobotSkill skill;
    double last_sent = 0;
  };
  tiki_msg_RobotCommand safe(tiki_msg_RobotCommand c);

  const Settings& s_;
  Motion motion_;
  model::Field field_ = model::Field::division_a();
  int keeper_ = -1;
  std::array<PerRobot, model::kMaxRobotsPerTeam> robots_{};
  std::string decider_;
  BadInput bad_{"skills"};
};

}  // namespace tiki::skills
