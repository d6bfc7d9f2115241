// From a drive goal to a velocity command: head for the next waypoint round the ball and the
// defense areas (path.hpp), fast enough to be there soon and slow enough to brake in time over
// the rest of the way; turn to the asked heading; all in the robot's frame. Re-planned each frame.
#pragma once

#include <array>

#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/vec2.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

// Where and how a skill wants the robot to go this frame.
struct Drive {
  model::Vec2 target;        // m
  double heading = 0;        // rad to face
  double max_speed = 0;      // m/s; 0: the robot's limit
  double keep_off = 0;       // m, robot centre to ball centre on the way; 0: may touch the ball
  bool keeper = false;       // may enter our defense area
  double dribbler = 0;       // 0..1
  tiki_msg_KickKind kick = tiki_msg_KICK_NONE;
  double kick_speed = 0;     // m/s, arms the kicker when > 0
};

class Motion {
 public:
  explicit Motion(const Settings& s) : s_(s) {}
  tiki_msg_RobotCommand drive(const tiki_msg_RobotState& robot, const Drive& d, model::Vec2 ball,
                              const model::Field& field, double now, double dt);
  // A full stop.
  static tiki_msg_RobotCommand stop(std::uint8_t id, double now);
  // Forgets a robot's last velocity (after a stop).
  void reset(std::uint8_t id) { last_vel_[id % model::kMaxRobotsPerTeam] = {}; }

 private:
  const Settings& s_;
  std::array<model::Vec2, model::kMaxRobotsPerTeam> last_vel_{};  // field frame, per robot
};

}  // namespace tiki::skills
