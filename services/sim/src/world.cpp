#include "tiki/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ball_physics.hpp"
#include "body.hpp"

namespace tiki::sim {

namespace {

constexpr double kPi = std::numbers::pi;

// The contact normal from a to b; along `fallback` when they coincide.
Vec2 normal_between(Vec2 a, Vec2 b, Vec2 fallback) {
  const Vec2 d = b - a;
  const double n = d.norm();
  return n > 1e-12 ? d * (1.0 / n) : fallback;
}

// Commands waiting beyond this many per robot are applied early (a flood never grows the queue).
constexpr std::size_t kMaxPendingCommands = 4096;

// What the simulator needs of a robot spec to build its body: sizes and limits, and a bar that
// fits inside the round body.
bool valid_spec(const model::RobotParams& s) {
  for (double v : {s.radius, s.height, s.max_speed, s.center_to_dribbler, s.dribbler_width,
                   s.kick_flat_max, s.kick_chip_max}) {
    if (!(v > 0) || !std::isfinite(v)) return false;
  }
  return s.center_to_dribbler <= s.radius && s.dribbler_width <= model::widest_dribbler(s);
}

}  // namespace

Vec2 GoalWall::closest(Vec2 p) const {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + ab * t;
}

FieldMarkings FieldMarkings::division(Division d) {
  FieldMarkings m;
  if (d == Division::B) m.penalty_mark_distance = 6.0;
  return m;
}

WorldConfig WorldConfig::division(Division d) {
  WorldConfig c;
  c.field = field_of(d);
  c.markings = FieldMarkings::division(d);
  return c;
}

Vec2 World::formation(const Field& field, int index, int count, bool positive_half) {
  const double side = positive_half ? 1.0 : -1.0;
  if (index == 0) return {side * (field.half_length() - 0.3), 0.0};  // keeper in front of its goal
  // The others in rows between the centre circle and the defense area, at most 4 a row.
  const int others = count - 1;
  const int rows = (others + 3) / 4;
  const int k = index - 1;
  const int base = others / rows, extra = others % rows;
  int row = 0, first = 0;
  while (k >= first + base + (row < extra ? 1 : 0)) {
    first += base + (row < extra ? 1 : 0);
    ++row;
  }
  const int in_row = base + (row < extra ? 1 : 0);
  const double x_near = 1.0;
  const double x_far = field.half_length() - field.defense_depth - 0.4;
  const double x = rows > 1 ? x_near + (x_far - x_near) * row / (rows - 1) : x_near;
  const double y = field.half_width() * 0.8 * (2.0 * (k - first + 0.5) / in_row - 1.0);
  return {side * x, y};
}

World::World(WorldConfig config) : config_(std::move(config)) {
  if (!(config_.step_hz > 0)) throw std::invalid_argument("step rate must be positive");
  if (config_.robots_per_team < 0 || config_.robots_per_team > kMaxRobotsPerTeam) {
    throw std::invalid_argument("robots per team must be 0.." + std::to_string(kMaxRobotsPerTeam));
  }
  const model::RobotParams& r = config_.robot;
  const SimRobotParams& rs = config_.robot_sim;
  const SimBallParams& bs = config_.ball_sim;
  const model::BallParams& b = config_.ball;
  const Field& f = config_.field;
  for (double v : {f.length, f.width, r.radius, r.height, r.max_speed, rs.mass, rs.inertia,
                   rs.drive_force, rs.brake_force, rs.drive_torque, rs.angular_speed_max,
                   b.radius, b.gravity, bs.mass, bs.inertia_factor}) {
    if (!(v > 0)) {
      throw std::invalid_argument("field, robot and ball sizes, masses, forces and limits must be "
                                  "positive");
    }
  }
  for (double v : {f.boundary, rs.contact_margin, bs.sliding_friction,
                   bs.rolling_resistance, bs.min_hop_speed, config_.bounce_min_speed,
                   rs.dribbler_catch_speed, rs.dribbler_max_acc, config_.command_latency,
                   b.max_speed}) {
    if (!(v >= 0)) throw std::invalid_argument("kick, friction and contact parameters must not be negative");
  }
  for (double v : {rs.restitution, rs.front_restitution, bs.ground_restitution,
                   bs.robot_restitution, bs.wall_restitution, bs.goal_restitution,
                   bs.goal_friction}) {
    if (!(v >= 0 && v <= 1)) throw std::invalid_argument("restitutions and goal friction must be in [0, 1]");
  }
  if (!valid_spec(r)) throw std::invalid_argument("the robot spec's dribbler bar must lie within its body");
  if (!(rs.front_half_angle > 0 && rs.front_half_angle < kPi / 2)) {
    throw std::invalid_argument("the robot's front half angle must be in (0, pi/2)");
  }
  if (!std::isfinite(rs.kick_spin)) throw std::invalid_argument("kick spin must be finite");
  if (!(config_.goal.wall_thickness > 0 && config_.goal.height > 0 && f.goal_width > 0 &&
        f.goal_depth > 0)) {
    throw std::invalid_argument("goal width, depth, wall thickness and height must be positive");
  }
  dt_ = 1.0 / config_.step_hz;
  // Each goal: two side walls from the posts back, and the back wall; centre lines half a
  // thickness outside the goal's inner rectangle (goal_width x goal_depth).
  const double half_t = config_.goal.wall_thickness / 2;
  const double y_side = f.goal_width / 2 + half_t;
  const double x_back = f.half_length() + f.goal_depth + half_t;
  for (double side : {1.0, -1.0}) {
    const double x_post = side * f.half_length();
    goal_walls_.push_back({{x_post, y_side}, {side * x_back, y_side}, half_t});
    goal_walls_.push_back({{x_post, -y_side}, {side * x_back, -y_side}, half_t});
    goal_walls_.push_back({{side * x_back, -y_side}, {side * x_back, y_side}, half_t});
  }
  for (Team team : {Team::Blue, Team::Yellow}) {
    const bool positive = (team == Team::Blue) == config_.blue_on_positive_half;
    for (int i = 0; i < config_.robots_per_team; ++i) {
      add_robot(team, i, formation(config_.field, i, config_.robots_per_team, positive),
                positive ? kPi : 0.0);
    }
  }
}

Robot* World::find(Team team, int id) {
  for (auto& r : robots_) {
    if (r.team == team && r.id == id) return &r;
  }
  return nullptr;
}

const Robot* World::find(Team team, int id) const {
  return const_cast<World*>(this)->find(team, id);
}

bool World::add_robot(Team team, int id, Vec2 pos, double heading) {
  if (id < 0 || id >= kMaxRobotsPerTeam || find(team, id) != nullptr) return false;
  Robot r;
  r.team = team;
  r.id = id;
  r.pos = pos;
  r.heading = wrap_angle(heading);
  const auto& own = specs_[team == Team::Blue ? 0 : 1][id];
  r.spec = own ? *own : config_.robot;
  const auto at = std::find_if(robots_.begin(), robots_.end(), [&](const Robot& o) {
    return o.team > team || (o.team == team && o.id > id);
  });
  robots_.insert(at, r);
  return true;
}

bool World::remove_robot(Team team, int id) {
  return std::erase_if(robots_, [&](const Robot& r) { return r.team == team && r.id == id; }) > 0;
}

bool World::set_spec(Team team, int id, const model::RobotParams& spec) {
  if (id < 0 || id >= kMaxRobotsPerTeam || !valid_spec(spec)) return false;
  specs_[team == Team::Blue ? 0 : 1][id] = spec;
  if (Robot* r = find(team, id)) r->spec = spec;
  return true;
}

bool World::in_goal(Vec2 p) const {
  const Field& f = config_.field;
  return std::abs(p.x) > f.half_length() && std::abs(p.x) < f.half_length() + f.goal_depth &&
         std::abs(p.y) < f.goal_width / 2;
}

void World::command(Robot& r, const RobotCommand& c) {
  r.commanded_at = time_;
  if (config_.command_latency <= 0) {
    r.command = c;
    return;
  }
  if (r.pending.size() >= kMaxPendingCommands) {
    r.command = r.pending.front().second;
    r.pending.pop_front();
  }
  r.pending.emplace_back(time_ + config_.command_latency, c);
}

void World::apply_due_commands() {
  for (auto& r : robots_) {
    while (!r.pending.empty() && r.pending.front().first <= time_ + 1e-9) {
      r.command = r.pending.front().second;
      r.pending.pop_front();
    }
    if (config_.command_timeout > 0 && r.pending.empty() && time_ - r.commanded_at > config_.command_timeout) {
      r.command = RobotCommand{};  // the watchdog: wheels, kicker and dribbler stop
    }
  }
}

void World::clear_around_ball(double clearance) {
  for (auto& r : robots_) {
    const double reach = r.spec.radius + config_.ball.radius + clearance;
    if ((r.pos - ball_.pos).norm() >= reach) continue;
    r.pos = ball_.pos + normal_between(ball_.pos, r.pos, Vec2::polar(1.0, r.heading + kPi)) * reach;
    r.vel = {};
    r.angular = 0.0;
  }
}

void World::set_ball(const Ball& b) {
  ball_ = b;
  if (!b.airborne() && !b.sliding) ball_.spin = ball_physics::rolling_spin(b.vel, config_.ball.radius);
}

void World::step() {
  apply_due_commands();
  move_robots();
  collide_robots();
  ball_before_ = ball_.pos;
  ball_physics::advance(ball_, {config_.ball_sim, config_.ball.radius, config_.ball.gravity}, dt_);
  ball_walls();
  ball_goals();
  ball_robots();
  ball_.sliding = !ball_.airborne() &&
                  ball_physics::slip(ball_, config_.ball.radius).norm() > 1e-9;
  time_ += dt_;
  ++steps_;
}

void World::ball_robots() {
  for (auto& r : robots_) {
    const Vec2 vel_before = ball_.vel;
    r.ball_contact = ball_robot(r);
    if (!r.ball_contact) {
      r.holding = false;
      continue;
    }
    last_touch_ = {r.team, r.id};
    if (r.command.kick_speed > 0.0) {
      kick(r);
    } else if (r.command.dribbler > 0.0) {
      dribble(r, vel_before);
    } else {
      r.holding = false;
    }
  }
}

// The kicker sets the ball's velocity along the heading (a chip: at the kick angle), its speed
// clamped to the spec's kicker limits, plus the robot's own velocity where the bar touches the
// ball (as on a real robot and in the ER-Force simulator: a kick from a robot moving onto the
// ball leaves faster), with the configured spin.
void World::kick(Robot& r) {
  const RobotCommand& c = r.command;
  Ball& b = ball_;
  const bool chip = c.kick_angle > 0;
  const double speed = std::min(c.kick_speed, chip ? r.spec.kick_chip_max : r.spec.kick_flat_max);
  const Vec2 arm = b.pos - r.pos;
  const Vec2 v_body = r.vel + Vec2{-arm.y, arm.x} * r.angular;
  b.vel = Vec2::polar(1.0, r.heading) * (speed * std::cos(c.kick_angle)) + v_body;
  b.vz = speed * std::sin(c.kick_angle);
  b.spin = ball_physics::rolling_spin(b.vel, config_.ball.radius) * config_.robot_sim.kick_spin;
  b.hops = 0;
  r.holding = false;
  ++kicks_;
  last_kick_ = {r.team, r.id};
  last_kick_speed_ = std::hypot(b.vel.norm(), b.vz);
}

// The dribbler bar keeps a touching ball against it, moving with the body at the contact point,
// as long as the ball came slower than the catch speed relative to the bar, or, once held, is not
// pulled harder than dribbler_max_acc (a hard turn or push loses it). Held in a mouth, the ball
// stays clear of its sides.
void World::dribble(Robot& r, Vec2 ball_vel_before) {
  const SimRobotParams& rs = config_.robot_sim;
  const double ball_r = config_.ball.radius;
  Ball& b = ball_;
  const Vec2 p = (b.pos - r.pos).rotated(-r.heading);
  const double x = r.spec.ball_at_dribbler(ball_r);
  const double half_width = Body(r.spec, rs).held_half_width(ball_r);
  const Vec2 arm = Vec2{x, std::clamp(p.y, -half_width, half_width)}.rotated(r.heading);
  const Vec2 v_hold = r.vel + Vec2{-arm.y, arm.x} * r.angular;
  const double pull = (v_hold - ball_vel_before).norm();
  const bool keeps = r.holding ? pull <= rs.dribbler_max_acc * dt_ : pull <= rs.dribbler_catch_speed;
  r.holding = keeps;
  if (!keeps) return;
  b.pos = r.pos + arm;
  b.vel = v_hold;
  b.spin = ball_physics::rolling_spin(b.vel, ball_r);
}

}  // namespace tiki::sim
