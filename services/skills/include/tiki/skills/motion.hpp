// From a drive goal to a velocity command: on the last leg, model/'s time-optimal trajectory to
// rest on the target; towards an intermediate waypoint round the robots (planner.hpp), the ball and
// the defense areas (path.hpp), fast enough to be there soon and slow enough to brake in time over
// the rest of the way and to turn at the waypoint; then keep it
// from running into an area it must stay out of (path.hpp's area_limit) and hold the closing speed
// on every robot nearby (crash.hpp); turn to the asked heading; all in the robot's frame.
// Re-planned each frame: see() the world state first, then drive() each robot of ours in turn
// (each plans among the paths of those planned before it this frame, and the last frame's).
// Latency: a robot is driven from where its last command takes it by the time this one acts
// (the world state's age plus the settings' command latency), heading included.
#pragma once

#include <array>

#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/vec2.hpp"
#include "tiki/skills/obstacles.hpp"
#include "tiki/skills/planner.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

// Where and how a skill wants the robot to go this frame.
struct Drive {
  model::Vec2 target;        // m
  double heading = 0;        // rad to face
  double max_speed = 0;      // m/s; 0: the robot's limit
  double max_turn = 0;       // rad/s; 0: the settings' turn rate limit
  model::Vec2 target_vel;    // m/s the target moves with (fed forward: a moving target is kept up with)
  double keep_off = 0;       // m, robot centre to ball centre on the way; 0: may touch the ball
  // Unit direction of a line to keep to (a catch giving way along the ball's line); zero: none.
  // The robot gets onto it first (across it on an axis of its own), then moves along it at
  // target_vel; another robot then only slows it along the line, never pushes it off it.
  model::Vec2 line;
  bool keeper = false;       // may enter our defense area
  // On the ball (kicking, dribbling, giving way to it): slow, so robots beside it are not planned
  // round (the crash limit still holds); the rules allow such contact.
  bool at_ball = false;
  double dribbler = 0;       // 0..1
  tiki_msg_KickKind kick = tiki_msg_KICK_NONE;
  double kick_speed = 0;     // m/s, arms the kicker when > 0
};

class Motion {
 public:
  explicit Motion(const Settings& s) : s_(s), planner_(s) {}
  // The robots to keep off this frame (none before the first call).
  void see(const tiki_msg_WorldState& world, double now);
  tiki_msg_RobotCommand drive(const tiki_msg_RobotState& robot, const Drive& d, model::Vec2 ball,
                              const model::Field& field, double now, double dt);
  // A full stop.
  static tiki_msg_RobotCommand stop(std::uint8_t id, double now);
  // Forgets a robot's last velocity (after a stop).
  void reset(std::uint8_t id) {
    last_vel_[id % model::kMaxRobotsPerTeam] = {};
    last_turn_[id % model::kMaxRobotsPerTeam] = 0;
    paths_[id % model::kMaxRobotsPerTeam].t0 = -1;
    planner_.reset(id);
  }
  // The newest plan of a robot (its way, whether it is clear, how many candidates it took).
  const PlanResult& plan(std::uint8_t id) const { return plans_[id % model::kMaxRobotsPerTeam]; }
  const Obstacles& obstacles() const { return obstacles_; }

 private:
  const Settings& s_;
  Planner planner_;
  Obstacles obstacles_;
  std::array<PlannedPath, model::kMaxRobotsPerTeam> paths_{};
  std::array<PlanResult, model::kMaxRobotsPerTeam> plans_{};
  std::array<model::Vec2, model::kMaxRobotsPerTeam> last_vel_{};  // field frame, per robot
  std::array<double, model::kMaxRobotsPerTeam> last_turn_{};       // rad/s, per robot
  double ahead_ = 0;  // s from the world state to this frame's commands taking effect
};

}  // namespace tiki::skills
