// The robot command the radio tests send, field by field; each test names its own defaults.
#pragma once

#include <cstdint>

#include "control.h"
#include "tiki/radio/command_table.hpp"

namespace tiki::radio::test {

// The limits the command table's tests run with (tiki-radio takes its own from the physics file).
inline constexpr Limits kLimits{4.0, 10.0, 6.5, 0.1};

inline tiki_msg_RobotCommand robot_command(std::uint8_t id, double fwd, double left, double ang, double dribbler,
                                           double t_issued = 0, tiki_msg_KickKind kick = tiki_msg_KICK_NONE,
                                           double kick_speed = 0) {
  tiki_msg_RobotCommand c{};
  c.robot_id = id;
  c.vel_forward = fwd;
  c.vel_left = left;
  c.vel_angular = ang;
  c.kick_kind = kick;
  c.kick_speed = kick_speed;
  c.dribbler = dribbler;
  c.t_issued = t_issued;
  return c;
}

}  // namespace tiki::radio::test
