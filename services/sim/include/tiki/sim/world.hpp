// The simulated field: robots of both teams and one ball, advanced in fixed steps. SI units
// throughout (m, s, rad, m/s, rad/s). The simulator's physics are its own, integrated step by
// step, not the closed forms every predicting process uses (model/): the ball carries linear
// velocity and spin, slides under Coulomb friction until its contact point stops slipping, then
// rolls against rolling resistance, flies under gravity and bounces off the ground, the walls and
// the robots with restitution; robots have mass and a moment of inertia, their motors' forces
// bring them to the commanded velocity, and they collide with each other and the walls by
// impulses. From model/ only sizes and limits are read (radii, top speed, gravity, the rules'
// ball speed). No randomness: the same commands give the same world, step for step.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tiki/model/ball.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::sim {

enum class Team : std::uint8_t { Blue, Yellow };
inline const char* team_name(Team t) { return t == Team::Blue ? "blue" : "yellow"; }

using model::kMaxRobotsPerTeam;  // robot ids per team are 0..kMaxRobotsPerTeam-1

// The game's 2-D vector (model/), so the sim's physics share types with the searches.
using Vec2 = model::Vec2;
using model::wrap_angle;  // into [-pi, pi]

enum class Division : std::uint8_t { A, B };

// The field's sizes are model/'s (playing area, goals, defense areas, boundary).
using Field = model::Field;
inline Field field_of(Division d) {
  return d == Division::A ? Field::division_a() : Field::division_b();
}
// Where the walls stand, at the boundary's outer edge (the ball bounces there, robots stop there).
inline double wall_x(const Field& f) { return f.half_length() + f.boundary; }
inline double wall_y(const Field& f) { return f.half_width() + f.boundary; }

// The markings the vision geometry describes and model::Field has no use for [m].
struct FieldMarkings {
  double center_circle_radius = 0.5;
  double line_thickness = 0.01;
  double penalty_mark_distance = 8.0;  // from the goal centre
  static FieldMarkings division(Division d);
};

// The robot's body and drive as the simulator moves it; its size, top speed, dribbler bar and
// kicker's limits are its robot spec's (model::RobotParams: the physics file's "ours" class, or
// what a SimulatorConfig sent for it).
struct SimRobotParams {
  double mass = 2.5;                // kg
  double inertia = 0.012;           // kg m^2 about the vertical axis
  double drive_force = 7.5;         // N: most the wheels push with while speeding up
  double brake_force = 12.5;        // N: most they push with while slowing down
  double drive_torque = 0.36;       // N m: most the wheels turn the body with
  double angular_speed_max = 10.0;  // rad/s
  double restitution = 0.3;         // normal speed kept when a robot hits a robot or a wall
  // Spin a kick gives, as a share of the rolling spin at the ball's horizontal speed (0: none,
  // below 0: back spin).
  double kick_spin = 0.0;
  // rad: half the angle the hull's flat front spans seen from the centre; the front stands at
  // radius * cos(front_half_angle) from the centre (0.0795 m for a 0.09 m body, the ER-Force
  // simulator's robot). A dribbler bar set back from it (the spec's center_to_dribbler) sits in a
  // mouth as wide as the bar; one farther out than the front makes the front.
  double front_half_angle = 0.4877;
  double contact_margin = 0.003;    // m, gap up to which the ball counts as touching the bar
  double front_restitution = 0.35;  // normal speed the ball keeps off the front (damped)
  double dribbler_catch_speed = 1.5;  // m/s: a ball faster than this relative to the front bounces
  double dribbler_max_acc = 6.0;    // m/s^2: the held ball slips away when pulled harder

  // The front's distance from the centre, for a body of this spec [m].
  double front_distance(const model::RobotParams& spec) const {
    return std::max(spec.radius * std::cos(front_half_angle), spec.center_to_dribbler);
  }
};

// The ball's material and contacts as the simulator moves it; its radius, gravity and the rules'
// speed limit are model::BallParams' (whose decelerations go out, nominal, as the vision
// geometry's ball models, and are not used here).
struct SimBallParams {
  double mass = 0.046;            // kg (a golf ball)
  double inertia_factor = 0.4;    // I = inertia_factor m r^2 (0.4: a solid sphere)
  double sliding_friction = 0.35; // Coulomb coefficient ball-carpet while the contact slips
  double rolling_resistance = 0.035;  // rolling deceleration / g
  double ground_restitution = 0.55;   // vertical speed kept at a landing
  double min_hop_speed = 0.25;    // m/s: a bounce slower than this leaves the ball on the ground
  double robot_restitution = 0.55;  // normal speed kept off a robot's round body
  double wall_restitution = 0.5;  // share of the normal speed kept at a wall (and a goal's outside)
  // Share kept at a goal's inside walls: the rules line them with energy-absorbing material, so a
  // ball shot in stays in.
  double goal_restitution = 0.02;
  // Share of its speed along a goal's inside wall the ball loses there (the material grips it).
  double goal_friction = 0.5;
};

// The goals as objects (their width and depth are model::Field's): back and side walls of this
// thickness and height; the side walls' front ends are the posts.
struct GoalParams {
  double wall_thickness = 0.02;  // m (the rules' 20 mm)
  double height = 0.155;         // m: a ball higher than this flies over the walls
};

// One goal wall: a capsule around the segment a-b, `radius` thick on each side [m].
struct GoalWall {
  Vec2 a, b;
  double radius = 0.0;
  // The closest point of the segment to p.
  Vec2 closest(Vec2 p) const;
};

// What a robot was last told to do (it keeps doing it until told otherwise, as simulators do, or
// until its own watchdog stops it: WorldConfig::command_timeout).
struct RobotCommand {
  enum class Frame : std::uint8_t { Local, Global };
  Frame frame = Frame::Local;
  double v1 = 0.0;          // m/s: forward (local) or x (global)
  double v2 = 0.0;          // m/s: left (local) or y (global)
  double angular = 0.0;     // rad/s, counter-clockwise
  double kick_speed = 0.0;  // m/s; > 0 arms the kicker
  double kick_angle = 0.0;  // rad above the ground; > 0 is a chip
  double dribbler = 0.0;    // rad/s of the dribbler bar; > 0 holds a touching ball
};

struct Robot {
  Team team = Team::Blue;
  int id = 0;
  Vec2 pos;              // m, field frame
  double heading = 0.0;  // rad, from +x counter-clockwise
  Vec2 vel;              // m/s, field frame
  double angular = 0.0;  // rad/s
  RobotCommand command;  // in effect now
  double commanded_at = 0.0;  // s (simulation time): when the last command arrived
  // Commands received and not yet in effect (command latency): simulation time due, command.
  std::deque<std::pair<double, RobotCommand>> pending;
  // The last command received (the one a new partial command updates).
  const RobotCommand& latest_command() const {
    return pending.empty() ? command : pending.back().second;
  }
  model::RobotParams spec;  // its body, drive, dribbler bar and kicker
  bool ball_contact = false;  // the ball touches the dribbler bar after the last step
  bool holding = false;       // the dribbler held the ball in the last step
};

struct Ball {
  Vec2 pos;              // m
  double z = 0.0;        // m above the ground
  Vec2 vel;              // m/s
  double vz = 0.0;       // m/s
  // rad/s about the horizontal axes x and y (a spin about the vertical changes nothing here).
  Vec2 spin;
  bool sliding = false;  // on the ground with its contact point slipping (after the last step)
  int hops = 0;          // landings since it last left the ground
  bool airborne() const { return z > 0.0 || vz > 0.0; }
};

struct WorldConfig {
  Field field = Field::division_a();
  FieldMarkings markings;
  // Every robot of both teams (the physics file's "ours" class), until a spec of its own is set.
  model::RobotParams robot;
  SimRobotParams robot_sim;
  model::BallParams ball;
  SimBallParams ball_sim;
  GoalParams goal;
  // m/s: contacts closing slower than this do not bounce (a robot pressed on a wall rests on it).
  double bounce_min_speed = 0.1;
  double command_latency = 0.0;  // s (simulation time) from a command's arrival to its effect
  // s (simulation time): a robot told nothing for longer stops, as a real robot's firmware does
  // (0: it keeps its last command for ever, as grSim and the ER-Force simulator do).
  double command_timeout = 0.0;
  int robots_per_team = 6;
  double step_hz = 200.0;
  bool blue_on_positive_half = false;  // false: blue defends the -x goal

  // A division's field and markings, with model/'s default physics.
  static WorldConfig division(Division d);
};

class World {
 public:
  explicit World(WorldConfig config);

  // Advances the world by one fixed step of 1/step_hz seconds.
  void step();
  double time() const { return time_; }  // s since the start
  std::uint64_t steps() const { return steps_; }
  double dt() const { return dt_; }
  const WorldConfig& config() const { return config_; }

  const Ball& ball() const { return ball_; }
  // Places the ball with its velocities. On the ground and not `sliding`, it rolls (its spin is
  // made the rolling spin); otherwise its spin is as given (zero: a pure slide).
  void set_ball(const Ball& b);
  // Moves robots whose body is within `clearance` of the ball out of the way and stops them.
  void clear_around_ball(double clearance);

  // Robots ordered by team (blue first), then id.
  const std::vector<Robot>& robots() const { return robots_; }
  Robot* find(Team team, int id);
  const Robot* find(Team team, int id) const;
  // false when the id is out of range or the robot is already there.
  bool add_robot(Team team, int id, Vec2 pos, double heading);
  bool remove_robot(Team team, int id);
  // Robot `id` of `team` is built as `spec` from now on (also when it is added later); false
  // when the id is out of range or the spec is not a body (world.cpp checks what it needs).
  bool set_spec(Team team, int id, const model::RobotParams& spec);
  // A command received now for robot r: in effect after the command latency (at once when 0).
  void command(Robot& r, const RobotCommand& c);
  // The walls of both goals (ball and robots collide with them).
  const std::vector<GoalWall>& goal_walls() const { return goal_walls_; }
  // Whether p lies inside a goal (behind the goal line, between the side walls).
  bool in_goal(Vec2 p) const;
  // Kicks so far (tests and the log).
  std::uint64_t kicks() const { return kicks_; }
  // Who kicked last and how hard, and who touched the ball last (kick, dribble or push).
  struct Touch {
    Team team = Team::Blue;
    int id = -1;  // -1: nobody yet
  };
  const Touch& last_kick() const { return last_kick_; }
  double last_kick_speed() const { return last_kick_speed_; }
  const Touch& last_touch() const { return last_touch_; }

  // The start formation: robot `index` of `count`, for a team on the given side.
  static Vec2 formation(const Field& field, int index, int count, bool positive_half);

 private:
  void move_robots();                    // robot_physics.cpp
  void keep_inside(Robot& r) const;      // collisions.cpp, from here down
  void collide_robots();
  void ball_walls();
  void ball_goals();
  // The ball against one robot's body, front and dribbler bar: true when it touches the bar.
  bool ball_robot(Robot& r);
  void ball_robots();                    // world.cpp: contacts, then kicks and the dribbler
  void kick(Robot& r);
  // Holds a ball that touches the front, unless it came (or is pulled) too fast.
  void dribble(Robot& r, Vec2 ball_vel_before);
  void apply_due_commands();

  WorldConfig config_;
  double dt_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t kicks_ = 0;
  Touch last_kick_, last_touch_;
  double last_kick_speed_ = 0.0;
  Ball ball_;
  Vec2 ball_before_;  // the ball's position before this step's motion (goal wall crossings)
  std::vector<Robot> robots_;
  std::vector<GoalWall> goal_walls_;
  // Specs set for robots by team (blue, yellow) and id; unset: config_.robot.
  std::array<std::array<std::optional<model::RobotParams>, kMaxRobotsPerTeam>, 2> specs_;
};

}  // namespace tiki::sim
