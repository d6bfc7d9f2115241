// A small state machine per robot: the intent's kind picks the skill, the skill keeps its phase
// from frame to frame (reset when the kind changes) and answers each world state with a drive
// goal. One file per skill under src/; the kinds without their full skill yet run a stand-in and
// say so (Step::simplified).
#pragma once

#include <string>

#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"
#include "tiki/skills/motion.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

// What a skill sees this frame.
struct Scene {
  const tiki_msg_WorldState& world;
  const tiki_msg_RobotState& robot;
  const model::Field& field;
  const Settings& s;
  double now;  // s
  bool keeper = false;  // this robot is our keeper (the referee's goalie)
  model::Vec2 ball() const { return {world.ball.pos.x, world.ball.pos.y}; }
  model::Vec2 ball_vel() const { return {world.ball.vel.x, world.ball.vel.y}; }
  model::Vec2 pos() const { return {robot.pos.x, robot.pos.y}; }
  // Robot centre to ball centre when the ball touches the front.
  double reach() const { return s.robot.radius + s.ball.radius; }
  const tiki_msg_RobotState* opponent(int id) const;
};

// A skill's answer for one frame.
struct Step {
  Drive drive;
  bool stop = false;          // brake to a halt instead of driving
  tiki_msg_SkillPhase phase = tiki_msg_SKILL_STOPPED;
  bool simplified = false;    // a stand-in for the kind's full skill
  std::string note;
};

// The skills; `phase`: the robot's phase in this kind so far (GOING on a fresh intent).
Step go_to(const tiki_msg_RobotIntent& in, const Scene& sc);
Step kick(const tiki_msg_RobotIntent& in, const Scene& sc, tiki_msg_SkillPhase phase);
Step receive(const tiki_msg_RobotIntent& in, const Scene& sc);
Step keep_goal(const tiki_msg_RobotIntent& in, const Scene& sc);
// Stand-ins (stand_ins.cpp): intercept, dribble_to, place_ball, mark, defend, drag.
Step stand_in(const tiki_msg_RobotIntent& in, const Scene& sc, tiki_msg_SkillPhase phase);

// The kick speed a KICK intent asks for, within the ball's limit: a chip without a speed lands
// at the target (model/'s chip_speed at the physics file's chip elevation).
double kick_speed_for(const tiki_msg_RobotIntent& in, model::Vec2 ball, const Settings& s);

class RobotSkill {
 public:
  // This frame's step for the intent (already checked); keeps the phase and since when.
  Step step(const tiki_msg_RobotIntent& in, const Scene& sc);
  // A frame without a live intent (or refused: kind is the refused one's): the robot stops.
  Step idle(tiki_msg_IntentKind kind, std::string note, tiki_msg_SkillPhase phase, double now);
  tiki_msg_IntentKind kind() const { return kind_; }
  double t_phase() const { return t_phase_; }

 private:
  void enter(tiki_msg_IntentKind kind, tiki_msg_SkillPhase phase, double now);
  tiki_msg_IntentKind kind_ = tiki_msg_INTENT_STOP;
  tiki_msg_SkillPhase phase_ = tiki_msg_SKILL_STOPPED;
  double t_phase_ = 0;
  bool first_ = true;    // no phase yet
  bool restart_ = true;  // the next intent starts at GOING
};

}  // namespace tiki::skills
