// Everything tiki-skills is tuned by, in one struct: the physics file's robot and ball (the same
// numbers the predictors use) and the skills' own tolerances, declared once in main with bind.
#pragma once

#include <array>
#include <optional>

#include "tiki/model/ball.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/rules.hpp"

namespace tiki::skills {

struct Settings {
  model::RobotParams robot;  // ours, from the physics file only (limits, radius, chip elevation)
  // Robots of ours built differently (the physics file's ours_<id>), by id; unset: robot.
  std::array<std::optional<model::RobotParams>, model::kMaxRobotsPerTeam> robots{};
  model::BallParams ball;    // radius, max_speed (the rules' kick limit)
  double max_angular = 6.0;          // rad/s turn rate limit
  double angle_gain = 8.0;           // 1/s heading feedback (a kick lines up in about 0.4 s)
  double position_tolerance = 0.01;  // m: closer than this counts as there
  // s from a command's sending to its effect on the robot (radio and firmware): each robot is
  // driven from where its last command takes it by then (the world state's own age is added)
  double command_latency = 0.0;
  double intent_timeout = 0.5;       // s: an older intent is not followed (stop)
  double world_timeout = 0.25;       // s: an older world state (capture time) stops every robot
  double stop_distance = model::rules::kStopBallDistance;  // m from the ball when keeping off it
  double keep_off_margin = 0.05;     // m planned beyond a keep-off radius (tracking error)
  double defense_margin = model::rules::kDefenseAreaMargin;  // m kept from their defense area
  double kick_approach = 0.12;       // m behind the ball where a kick lines up
  double align_tolerance = 0.02;     // rad: heading error at which the kicker arms
  double line_tolerance = 0.015;     // m off the kick line at which the kicker arms
  double kick_push_speed = 0.8;      // m/s onto the ball while the kicker is armed
  double kick_speed_margin = 0.9;    // m/s a kick's ball speed stays below the rules' limit (the
                                     // kicker is asked that less the robot's own speed along the
                                     // kick; the margin covers the tracking's and the kicker's errors)
  double dribble_speed = 0.5;        // m/s with the ball at the dribbler
  // m between the placed ball and the robot's front after a placement: the rules'
  // kPlacementRobotDistance plus a margin for the ball's and the robot's tracking
  double place_clearance = 0.12;
  double place_backoff_speed = 0.3;  // m/s backing off a placed ball (not to drag it along)
  // Path planning among robots (planner.hpp) and the crash limit (crash.hpp).
  double plan_horizon = 1.5;  // s of motion rolled out and checked against the robots
  double plan_step = 0.05;    // s between the checks
  double robot_margin = 0.06; // m kept between two robots' bodies on a planned way
  double speed_margin = 0.06; // s: that margin grows by this times the relative speed
  double crash_margin = 0.5;  // m/s the closing speed at contact stays below the rules' crash speed

  // Robot `id`'s spec: its own when it has one, else the class's.
  const model::RobotParams& robot_spec(int id) const {
    return id >= 0 && id < model::kMaxRobotsPerTeam && robots[id] ? *robots[id] : robot;
  }
};

static_assert(Settings{}.place_clearance > model::rules::kPlacementRobotDistance);

}  // namespace tiki::skills
