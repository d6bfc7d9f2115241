// A small state machine per robot: the intent's kind picks the skill, the skill keeps its phase
// from frame to frame (reset when the kind changes) and answers each world state with a drive
// goal. One file per skill under src/.
#pragma once

#include <optional>
#include <string>

#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"
#include "tiki/skills/motion.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

// m/s: a ball this fast is on its way somewhere (a pass, a shot); slower, it is only rolling out.
inline constexpr double kBallComing = 0.5;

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
  // This robot's spec (body, dribbler bar, kicker).
  const model::RobotParams& spec() const { return s.robot_spec(robot.id); }
  // Robot centre to ball centre when the ball touches the round body: kept on the way round it.
  double reach() const { return spec().radius + s.ball.radius; }
  // Robot centre to ball centre when the ball touches the dribbler bar: where it is held and the
  // kicker fires (nearer than reach() when the bar sits in a mouth).
  double at_bar() const { return spec().ball_at_dribbler(s.ball.radius); }
  const tiki_msg_RobotState* opponent(int id) const;
  // The heading that faces the ball (the robot's own when it stands on the ball).
  double facing_ball() const;
  // Where the ball's line crosses our goal line (y), when the ball moves towards it faster than
  // min_speed and that point lies between the posts or up to 0.15 m beside one.
  std::optional<double> towards_our_goal(double min_speed) const;
};

// A skill's answer for one frame.
struct Step {
  Drive drive;
  bool stop = false;          // brake to a halt instead of driving
  tiki_msg_SkillPhase phase = tiki_msg_SKILL_STOPPED;
  std::string note;
};

// What a skill keeps over the frames of one intent (cleared when the kind changes or restarts).
struct Memory {
  bool set = false;
  model::Vec2 at;    // DRIBBLE_TO: where the dribbling began; INTERCEPT: the point of the
                     // ball's path it goes to
  double side = 0;   // DRAG: +1 left of the line to the ball, -1 right; 0 once turned back
};

// The skills, one file each; `phase`: the robot's phase in this kind so far (GOING on a fresh
// intent).
Step go_to(const tiki_msg_RobotIntent& in, const Scene& sc);
Step kick(const tiki_msg_RobotIntent& in, const Scene& sc, tiki_msg_SkillPhase phase);
Step receive(const tiki_msg_RobotIntent& in, const Scene& sc);
Step intercept(const Scene& sc, Memory& m);
// DRIBBLE_TO (place false) and PLACE_BALL (place true), carry.cpp.
Step carry(model::Vec2 t, const Scene& sc, tiki_msg_SkillPhase phase, bool place, Memory& m);
Step keep_goal(const tiki_msg_RobotIntent& in, const Scene& sc);
Step mark(const tiki_msg_RobotIntent& in, const Scene& sc);    // mark.cpp
Step defend(const tiki_msg_RobotIntent& in, const Scene& sc);  // mark.cpp
Step drag(const tiki_msg_RobotIntent& in, const Scene& sc, Memory& m);

// Catching a ball (catch.cpp): meet it on its line at the point nearest `near`, facing it,
// dribbler on, giving way along its line as it comes when `give_way` (RECEIVING; GOING while not
// there yet); RECEIVED once caught.
Step catch_ball(const Scene& sc, model::Vec2 near, bool give_way);
// The ball is at the front and moves with the robot.
bool caught(const Scene& sc);

// The ball speed a KICK intent asks for, within the ball's limit: a chip without a speed lands
// at the target (model/'s chip_speed at the physics file's chip elevation).
double kick_speed_for(const tiki_msg_RobotIntent& in, model::Vec2 ball, const Settings& s);
// What the kicker is asked for a ball speed `ball_speed` along unit `dir` (flat or chip): the
// robot's own velocity adds to a kick's ball, so its share along the kick is taken off, within
// the robot's kicker limits.
double kicker_speed(double ball_speed, model::Vec2 dir, bool chip, const Scene& sc);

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
  Memory memory_;
  bool first_ = true;    // no phase yet
  bool restart_ = true;  // the next intent starts at GOING
};

}  // namespace tiki::skills
