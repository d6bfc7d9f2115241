// From an intent to a velocity command: drive to the intent's point along a trapezoidal speed
// profile (accelerate, cruise, brake in time), turn to face the ball or the target, in the robot's
// frame. The first version has no path planning: later skills add it; the command stays the same.
#pragma once

#include <array>
#include <optional>

#include "tiki/idl/topics.hpp"
#include "tiki/model/ball.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::skills {

struct Limits {
  // Our robots and the ball as the physics file has them (speed, acceleration, braking, radii,
  // the kick speed limit): the same numbers the predictors use.
  model::RobotParams robot;
  model::BallParams ball;
  double max_angular = 6.0;      // rad/s
  double angle_gain = 4.0;       // 1/s
  double position_tolerance = 0.01;  // m: closer than this counts as there
  double ball_gap = 0.01;        // m between the robot's front and the ball when getting it
  double intent_timeout = 0.5;   // s: an intent older than this is not followed (stop instead)
};

class Motion {
 public:
  explicit Motion(Limits l = {}) : limits_(l) {}
  // The command for one robot; dt: time since its last command (for acceleration limits).
  tiki_msg_RobotCommand command(const tiki_msg_RobotState& robot, const tiki_msg_RobotIntent& intent,
                                const tiki_msg_BallState& ball, double now, double dt);
  // A full stop, for robots without a live intent.
  static tiki_msg_RobotCommand stop(std::uint8_t id, double now);
  Limits& limits() { return limits_; }

 private:
  Limits limits_;
  std::array<model::Vec2, model::kMaxRobotsPerTeam> last_vel_{};  // field frame, per robot
};

}  // namespace tiki::skills
