#include "tiki/sim/world.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "tiki/model/ball_chip.hpp"
#include "tiki/model/ball_flat.hpp"

namespace tiki::sim {

namespace {

constexpr double kPi = std::numbers::pi;

// Moves `value` towards `target` by at most `step`.
double approach(double value, double target, double step) {
  if (target > value) return std::min(target, value + step);
  return std::max(target, value - step);
}

// The contact normal from a to b; along `fallback` when they coincide.
Vec2 normal_between(Vec2 a, Vec2 b, Vec2 fallback) {
  const Vec2 d = b - a;
  const double n = d.norm();
  return n > 1e-12 ? d * (1.0 / n) : fallback;
}

// Commands waiting beyond this many per robot are applied early (a flood never grows the queue).
constexpr std::size_t kMaxPendingCommands = 4096;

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
  const model::BallParams& b = config_.ball;
  const Field& f = config_.field;
  for (double v : {f.length, f.width, r.radius, r.height, r.max_accel, r.max_brake, r.max_speed,
                   rs.angular_acc_max, rs.angular_speed_max, b.radius, b.gravity, b.acc_slide,
                   b.acc_roll, b.k_switch}) {
    if (!(v > 0)) {
      throw std::invalid_argument(
          "field, robot and ball sizes, limits and decelerations must be positive");
    }
  }
  for (double v : {f.boundary, rs.kick_speed_max, rs.front_half_angle, rs.contact_margin,
                   config_.ball_sim.wall_restitution, config_.ball_sim.goal_restitution,
                   config_.ball_sim.goal_friction,
                   config_.command_latency, b.max_speed, b.chip_damping_xy_first,
                   b.chip_damping_xy_others, b.chip_damping_z, b.chip_min_hop_height}) {
    if (!(v >= 0)) throw std::invalid_argument("kick and bounce parameters must not be negative");
  }
  if (b.k_switch > 1) throw std::invalid_argument("ball k_switch must be in (0, 1]");
  if (config_.ball_sim.goal_friction > 1) {
    throw std::invalid_argument("goal friction must be in [0, 1]");
  }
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
  const auto at = std::find_if(robots_.begin(), robots_.end(), [&](const Robot& o) {
    return o.team > team || (o.team == team && o.id > id);
  });
  robots_.insert(at, r);
  return true;
}

bool World::remove_robot(Team team, int id) {
  return std::erase_if(robots_, [&](const Robot& r) { return r.team == team && r.id == id; }) > 0;
}

bool World::in_goal(Vec2 p) const {
  const Field& f = config_.field;
  return std::abs(p.x) > f.half_length() && std::abs(p.x) < f.half_length() + f.goal_depth &&
         std::abs(p.y) < f.goal_width / 2;
}

void World::command(Robot& r, const RobotCommand& c) {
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
  }
}

void World::clear_around_ball(double clearance) {
  const double reach = config_.robot.radius + config_.ball.radius + clearance;
  for (auto& r : robots_) {
    if ((r.pos - ball_.pos).norm() >= reach) continue;
    r.pos = ball_.pos + normal_between(ball_.pos, r.pos, Vec2::polar(1.0, r.heading + kPi)) * reach;
    r.vel = {};
    r.angular = 0.0;
  }
}

void World::step() {
  apply_due_commands();
  move_robots();
  separate_robots();
  ball_before_ = ball_.pos;
  move_ball();
  ball_walls();
  ball_goals();
  ball_robots();
  time_ += dt_;
  ++steps_;
}

void World::move_robots() {
  const model::RobotParams& p = config_.robot;
  const SimRobotParams& ps = config_.robot_sim;
  for (auto& r : robots_) {
    const RobotCommand& c = r.command;
    // A local command is in the robot's frame as it turns, so rotate it by the current heading.
    Vec2 target = c.frame == RobotCommand::Frame::Local ? Vec2{c.v1, c.v2}.rotated(r.heading)
                                                        : Vec2{c.v1, c.v2};
    const double speed = target.norm();
    if (speed > p.max_speed) target = target * (p.max_speed / speed);
    const Vec2 dv = target - r.vel;
    const double limit = (target.norm() < r.vel.norm() ? p.max_brake : p.max_accel) * dt_;
    const double dv_norm = dv.norm();
    r.vel += dv_norm > limit ? dv * (limit / dv_norm) : dv;
    const double w_target = std::clamp(c.angular, -ps.angular_speed_max, ps.angular_speed_max);
    r.angular = approach(r.angular, w_target, ps.angular_acc_max * dt_);

    r.pos += r.vel * dt_;
    r.heading = wrap_angle(r.heading + r.angular * dt_);
    keep_inside(r);
  }
}

void World::keep_inside(Robot& r) const {
  // The walls stop a robot (no bounce).
  const double wx = wall_x(config_.field) - config_.robot.radius;
  const double wy = wall_y(config_.field) - config_.robot.radius;
  if (std::abs(r.pos.x) > wx) {
    r.pos.x = std::copysign(wx, r.pos.x);
    if (r.vel.x * r.pos.x > 0) r.vel.x = 0;
  }
  if (std::abs(r.pos.y) > wy) {
    r.pos.y = std::copysign(wy, r.pos.y);
    if (r.vel.y * r.pos.y > 0) r.vel.y = 0;
  }
  // The goal walls stop it too: pushed out of the wall's capsule, its speed into the wall gone.
  for (const GoalWall& w : goal_walls_) {
    const Vec2 q = w.closest(r.pos);
    const double reach = w.radius + config_.robot.radius;
    const double d = (r.pos - q).norm();
    if (d >= reach) continue;
    const Vec2 n = normal_between(q, r.pos, Vec2{r.pos.x > 0 ? -1.0 : 1.0, 0.0});
    r.pos = q + n * reach;
    const double into = r.vel.dot(n);
    if (into < 0) r.vel -= n * into;
  }
}

void World::separate_robots() {
  const double min_dist = 2 * config_.robot.radius;
  // A few passes settle a cluster; each pass pushes every overlapping pair half the overlap apart.
  for (int pass = 0; pass < 4; ++pass) {
    bool moved = false;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      for (std::size_t j = i + 1; j < robots_.size(); ++j) {
        Robot& a = robots_[i];
        Robot& b = robots_[j];
        const double d = (b.pos - a.pos).norm();
        if (d >= min_dist) continue;
        const Vec2 n = normal_between(a.pos, b.pos, Vec2{1.0, 0.0});
        const double push = (min_dist - d) / 2;
        a.pos -= n * push;
        b.pos += n * push;
        // Inelastic: when closing in, both take the mean speed along the normal.
        const double closing = (a.vel - b.vel).dot(n);
        if (closing > 0) {
          a.vel -= n * (closing / 2);
          b.vel += n * (closing / 2);
        }
        moved = true;
      }
    }
    for (auto& r : robots_) keep_inside(r);  // a push never goes through a wall
    if (!moved) break;
  }
}

void World::move_ball() {
  double left = dt_;
  if (ball_.airborne()) fly_ball(left);
  if (!ball_.airborne() && left > 0) roll_ball(left);
}

// model::ChipBall's flight: a parabola at constant ground speed; each landing keeps the
// dampings' share of the speeds, and once the next hop would be lower than chip_min_hop_height
// (or after the model's last hop) the ball rolls. Landings happen at their exact time within the
// step, so the stepped ball lands where the closed form does; `left` is what remains of the step
// after the last landing.
void World::fly_ball(double& left) {
  const model::BallParams& p = config_.ball;
  Ball& b = ball_;
  while (left > 0 && b.airborne()) {
    // The later root of z + vz t - g t^2 / 2 = 0.
    const double t_land =
        (b.vz + std::sqrt(b.vz * b.vz + 2 * p.gravity * std::max(b.z, 0.0))) / p.gravity;
    if (t_land > left) {
      b.pos += b.vel * left;
      b.z = std::max(0.0, b.z + (b.vz - 0.5 * p.gravity * left) * left);
      b.vz -= p.gravity * left;
      left = 0;
      return;
    }
    b.pos += b.vel * t_land;
    left -= t_land;
    b.z = 0.0;
    b.vel = b.vel * (b.hops == 0 ? p.chip_damping_xy_first : p.chip_damping_xy_others);
    // Landing speed: vz - g t_land (downwards); the bounce keeps chip_damping_z of it.
    b.vz = (p.gravity * t_land - b.vz) * p.chip_damping_z;
    ++b.hops;
    if (b.hops >= model::ChipBall::kMaxHops ||
        b.vz * b.vz < 2 * p.gravity * p.chip_min_hop_height) {
      b.vz = 0.0;  // the hops are over: it rolls like a flat ball (no sliding)
      b.sliding = false;
    }
  }
}

// model::FlatBall's two phases in closed form over the step: it slides down to the switch speed
// (possibly within this step), then rolls to a stop. Exact, so any step size lands on the model.
void World::roll_ball(double left) {
  Ball& b = ball_;
  const double speed = b.vel.norm();
  if (speed <= 0.0) {
    b.vel = {};
    b.sliding = false;
    return;
  }
  const auto flat = model::FlatBall::from_state(config_.ball, b.pos, b.vel,
                                                b.sliding ? b.switch_speed : speed);
  b.pos = flat.position(left);
  b.vel = flat.velocity(left);
  b.sliding = flat.sliding_at(left);
}

void World::ball_walls() {
  const double restitution = config_.ball_sim.wall_restitution;
  Ball& b = ball_;
  const double wx = wall_x(config_.field) - config_.ball.radius;
  const double wy = wall_y(config_.field) - config_.ball.radius;
  if (std::abs(b.pos.x) > wx) {
    b.pos.x = std::copysign(2 * wx - std::abs(b.pos.x), b.pos.x);
    if (b.vel.x * b.pos.x > 0) b.vel.x = -b.vel.x * restitution;
  }
  if (std::abs(b.pos.y) > wy) {
    b.pos.y = std::copysign(2 * wy - std::abs(b.pos.y), b.pos.y);
    if (b.vel.y * b.pos.y > 0) b.vel.y = -b.vel.y * restitution;
  }
}

// The goals' walls and posts: the ball bounces off them (a wall's inside keeps goal_restitution
// of the speed into it and loses goal_friction of the speed along it; its outside and the posts
// act as the field's walls). A ball above the goal's height flies over.
void World::ball_goals() {
  Ball& b = ball_;
  if (b.z > config_.goal.height) return;
  for (const GoalWall& w : goal_walls_) {
    const Vec2 q = w.closest(b.pos);
    const double reach = w.radius + config_.ball.radius;
    const double d = (b.pos - q).norm();
    if (d >= reach) continue;
    const Vec2 fallback{b.pos.x > 0 ? -1.0 : 1.0, 0.0};
    Vec2 n = normal_between(q, b.pos, fallback);
    // A fast ball may cross the wall's centre line within a step: it goes back out on the side it
    // came from.
    const Vec2 n_before = normal_between(w.closest(ball_before_), ball_before_, fallback);
    if (n.dot(n_before) < 0) n = n_before;
    b.pos = q + n * reach;
    const double into = b.vel.dot(n);
    if (into >= 0) continue;
    if (in_goal(b.pos)) {
      const Vec2 along = b.vel - n * into;
      b.vel = n * (-into * config_.ball_sim.goal_restitution) +
              along * (1.0 - config_.ball_sim.goal_friction);
    } else {
      b.vel -= n * (into * (1.0 + config_.ball_sim.wall_restitution));
    }
    b.sliding = false;
  }
}

void World::ball_robots() {
  const model::RobotParams& rp = config_.robot;
  const SimRobotParams& rs = config_.robot_sim;
  const model::BallParams& bp = config_.ball;
  Ball& b = ball_;
  const double reach = rp.radius + bp.radius;
  for (auto& r : robots_) {
    r.ball_contact = false;
    if (b.z > rp.height) continue;  // flies over
    const Vec2 n = normal_between(r.pos, b.pos, Vec2::polar(1.0, r.heading));
    const double dist = (b.pos - r.pos).norm();
    if (dist < reach) {
      // Pushed out of the robot's circle, taking the robot's speed along the normal if slower.
      b.pos = r.pos + n * reach;
      const double closing = r.vel.dot(n) - b.vel.dot(n);
      if (closing > 0) {
        b.vel += n * closing;
        b.sliding = false;
      }
      last_touch_ = {r.team, r.id};
    }
    if (b.airborne() || dist > reach + rs.contact_margin) continue;
    const double off_front = std::abs(wrap_angle(std::atan2(n.y, n.x) - r.heading));
    if (off_front > rs.front_half_angle) continue;
    r.ball_contact = true;
    last_touch_ = {r.team, r.id};
    const RobotCommand& c = r.command;
    if (c.kick_speed > 0.0) {
      const double speed = std::min(c.kick_speed, config_.kick_speed_limit());
      const double flat = speed * std::cos(c.kick_angle);
      b.vel = Vec2::polar(1.0, r.heading) * flat;
      b.vz = speed * std::sin(c.kick_angle);
      b.sliding = b.vz <= 0.0;
      b.switch_speed = bp.k_switch * flat;
      b.hops = 0;
      ++kicks_;
      last_kick_ = {r.team, r.id};
      last_kick_speed_ = speed;
    } else if (c.dribbler > 0.0) {
      // Held at the front: kept touching, moving with the robot's body at the contact point.
      const Vec2 arm = n * reach;
      b.pos = r.pos + arm;
      b.vel = r.vel + Vec2{-arm.y, arm.x} * r.angular;
      b.sliding = false;
    }
  }
}

}  // namespace tiki::sim
