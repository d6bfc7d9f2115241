// The simulator's ground truth as the game controller reads it (league coordinates, SI units), and
// its conversion from sim/truth (DDS).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tiki/idl/topics.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::gc {

enum class Team : std::uint8_t { Unknown, Blue, Yellow };
Team other(Team t);
const char* name_of(Team t);  // "blue", "yellow", "unknown"

struct TruthRobot {
  Team team = Team::Unknown;
  int id = 0;
  model::Vec2 pos, vel;
  bool ball_contact = false;  // the ball touches it
};
struct Truth {
  double t_sim = 0;  // s of simulated time
  model::Vec2 ball;
  double ball_z = 0;
  model::Vec2 ball_vel;
  double ball_vz = 0;
  std::vector<TruthRobot> robots;
  std::uint32_t kicks = 0;  // kicks since the simulator started
  Team last_kick_team = Team::Unknown;
  int last_kick_id = -1;
  double last_kick_speed = 0;  // m/s
  Team last_touch_team = Team::Unknown;
  int last_touch_id = -1;
};

Team team_of(tiki_msg_TeamColor c);
// nullopt, with the reason in *why, when the sample holds a non-finite number.
std::optional<Truth> truth_from(const tiki_msg_SimTruth& m, std::string* why = nullptr);

}  // namespace tiki::gc
