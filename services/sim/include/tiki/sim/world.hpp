// The simulated field: robots of both teams and one ball, advanced in fixed steps. SI units
// throughout (m, s, rad, m/s, rad/s). Deliberately simple physics (a later issue deepens it):
// robots track their commanded velocity under acceleration limits; the ball slides, then rolls,
// with constant decelerations (the two-phase model the vision geometry announces), flies under
// gravity after a chip; contacts are resolved by pushing circles apart. No randomness: the same
// commands give the same world, step for step.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "tiki/model/vec2.hpp"

namespace tiki::sim {

enum class Team : std::uint8_t { Blue, Yellow };
inline const char* team_name(Team t) { return t == Team::Blue ? "blue" : "yellow"; }

// Robot ids per team are 0..kMaxRobotsPerTeam-1 (the pass search is sized for 16 a team).
inline constexpr int kMaxRobotsPerTeam = 16;

// The game's 2-D vector (model/), so the sim's physics share types with the searches.
using Vec2 = model::Vec2;
using model::wrap_angle;  // into [-pi, pi]

enum class Division : std::uint8_t { A, B };

// The playing field and its markings [m]. Sizes follow the league's rules per division.
struct Field {
  double length = 12.0;     // between the goal lines
  double width = 9.0;       // between the touch lines
  double goal_width = 1.8;  // between the posts
  double goal_depth = 0.18;
  double boundary_width = 0.3;  // from the touch/goal lines out to the walls
  double defense_depth = 1.8;   // defense (penalty) area, from the goal line
  double defense_width = 3.6;
  double center_circle_radius = 0.5;
  double line_thickness = 0.01;
  double penalty_mark_distance = 8.0;  // from the goal centre

  static Field division(Division d);
  double half_length() const { return length / 2; }
  double half_width() const { return width / 2; }
  // Where the walls stand (the ball bounces there, robots stop there).
  double wall_x() const { return half_length() + boundary_width; }
  double wall_y() const { return half_width() + boundary_width; }
};

// One struct of robot physics, shared by every robot.
struct RobotParams {
  double radius = 0.09;             // m
  double height = 0.15;             // m; a ball higher than this flies over
  double acc_max = 3.0;             // m/s^2, speeding up
  double brake_max = 3.0;           // m/s^2, slowing down
  double speed_max = 3.0;           // m/s
  double angular_acc_max = 30.0;    // rad/s^2
  double angular_speed_max = 10.0;  // rad/s
  double kick_speed_max = 6.5;      // m/s; the rules' limit
  double front_half_angle = 0.45;   // rad, half the angle of the flat front (dribbler, kicker)
  double contact_margin = 0.005;    // m, gap up to which the ball counts as touching the front
};

// One struct of ball physics (the same numbers go out in the vision geometry's ball models).
struct BallParams {
  double radius = 0.0215;         // m
  double acc_slide = 3.0;         // m/s^2 (magnitude) while sliding after a kick
  double acc_roll = 0.3;          // m/s^2 (magnitude) while rolling
  double k_switch = 5.0 / 7.0;    // sliding turns to rolling below this share of the kick speed
  double wall_restitution = 0.5;  // share of the normal speed kept at a wall
  double chip_damping_xy_first_hop = 0.75;
  double chip_damping_xy_other_hops = 0.95;
  double chip_damping_z = 0.5;
  double gravity = 9.81;       // m/s^2
  double min_hop_speed = 0.1;  // m/s; a bounce slower than this ends the hops
};

// What a robot was last told to do (it keeps doing it until told otherwise, as simulators do).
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
  RobotCommand command;
  bool ball_contact = false;  // the ball touches the front (dribbler) after the last step
};

struct Ball {
  Vec2 pos;                   // m
  double z = 0.0;             // m above the ground
  Vec2 vel;                   // m/s
  double vz = 0.0;            // m/s
  bool sliding = false;       // sliding phase of a flat kick (decelerates with acc_slide)
  double switch_speed = 0.0;  // m/s at which sliding becomes rolling
  int hops = 0;               // bounces since the chip
  bool airborne() const { return z > 0.0 || vz > 0.0; }
};

struct WorldConfig {
  Field field;
  RobotParams robot;
  BallParams ball;
  int robots_per_team = 6;
  double step_hz = 200.0;
  bool blue_on_positive_half = false;  // false: blue defends the -x goal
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
  // Places the ball (velocities as given; rolling or sliding as asked).
  void set_ball(const Ball& b) { ball_ = b; }
  // Moves robots whose body is within `clearance` of the ball out of the way and stops them.
  void clear_around_ball(double clearance);

  // Robots ordered by team (blue first), then id.
  const std::vector<Robot>& robots() const { return robots_; }
  Robot* find(Team team, int id);
  const Robot* find(Team team, int id) const;
  // false when the id is out of range or the robot is already there.
  bool add_robot(Team team, int id, Vec2 pos, double heading);
  bool remove_robot(Team team, int id);
  // Kicks so far (tests and the log).
  std::uint64_t kicks() const { return kicks_; }

  // The start formation: robot `index` of `count`, for a team on the given side.
  static Vec2 formation(const Field& field, int index, int count, bool positive_half);

 private:
  void move_robots();
  void keep_inside(Robot& r) const;
  void separate_robots();
  void move_ball();
  void ball_walls();
  void ball_robots();

  WorldConfig config_;
  double dt_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t kicks_ = 0;
  Ball ball_;
  std::vector<Robot> robots_;
};

}  // namespace tiki::sim
