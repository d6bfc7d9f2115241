#include "tiki/sim/world.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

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

}  // namespace

Field Field::division(Division d) {
  Field f;
  if (d == Division::B) {
    f.length = 9.0;
    f.width = 6.0;
    f.goal_width = 1.0;
    f.defense_depth = 1.0;
    f.defense_width = 2.0;
    f.penalty_mark_distance = 6.0;
  }
  return f;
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
  const RobotParams& r = config_.robot;
  const BallParams& b = config_.ball;
  for (double v : {r.radius, r.height, r.acc_max, r.brake_max, r.speed_max, r.angular_acc_max,
                   r.angular_speed_max, b.radius, b.gravity}) {
    if (!(v > 0)) throw std::invalid_argument("robot and ball sizes and limits must be positive");
  }
  for (double v : {r.kick_speed_max, r.front_half_angle, r.contact_margin, b.acc_slide, b.acc_roll,
                   b.k_switch, b.wall_restitution, b.chip_damping_xy_first_hop,
                   b.chip_damping_xy_other_hops, b.chip_damping_z, b.min_hop_speed}) {
    if (!(v >= 0)) throw std::invalid_argument("ball and kick parameters must not be negative");
  }
  dt_ = 1.0 / config_.step_hz;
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
  move_robots();
  separate_robots();
  move_ball();
  ball_walls();
  ball_robots();
  time_ += dt_;
  ++steps_;
}

void World::move_robots() {
  const RobotParams& p = config_.robot;
  for (auto& r : robots_) {
    const RobotCommand& c = r.command;
    // A local command is in the robot's frame as it turns, so rotate it by the current heading.
    Vec2 target = c.frame == RobotCommand::Frame::Local ? Vec2{c.v1, c.v2}.rotated(r.heading)
                                                        : Vec2{c.v1, c.v2};
    const double speed = target.norm();
    if (speed > p.speed_max) target = target * (p.speed_max / speed);
    const Vec2 dv = target - r.vel;
    const double limit = (target.norm() < r.vel.norm() ? p.brake_max : p.acc_max) * dt_;
    const double dv_norm = dv.norm();
    r.vel += dv_norm > limit ? dv * (limit / dv_norm) : dv;
    const double w_target = std::clamp(c.angular, -p.angular_speed_max, p.angular_speed_max);
    r.angular = approach(r.angular, w_target, p.angular_acc_max * dt_);

    r.pos += r.vel * dt_;
    r.heading = wrap_angle(r.heading + r.angular * dt_);
    keep_inside(r);
  }
}

void World::keep_inside(Robot& r) const {
  // The walls stop a robot (no bounce).
  const double wall_x = config_.field.wall_x() - config_.robot.radius;
  const double wall_y = config_.field.wall_y() - config_.robot.radius;
  if (std::abs(r.pos.x) > wall_x) {
    r.pos.x = std::copysign(wall_x, r.pos.x);
    if (r.vel.x * r.pos.x > 0) r.vel.x = 0;
  }
  if (std::abs(r.pos.y) > wall_y) {
    r.pos.y = std::copysign(wall_y, r.pos.y);
    if (r.vel.y * r.pos.y > 0) r.vel.y = 0;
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
  const BallParams& p = config_.ball;
  Ball& b = ball_;
  if (b.airborne()) {
    b.pos += b.vel * dt_;
    b.z += b.vz * dt_ - 0.5 * p.gravity * dt_ * dt_;
    b.vz -= p.gravity * dt_;
    if (b.z <= 0.0) {
      b.z = 0.0;
      const double damping_xy =
          b.hops == 0 ? p.chip_damping_xy_first_hop : p.chip_damping_xy_other_hops;
      b.vel = b.vel * damping_xy;
      b.vz = -b.vz * p.chip_damping_z;
      ++b.hops;
      if (b.vz < p.min_hop_speed) {
        b.vz = 0.0;  // the hops are over: it rolls like a flat ball
        b.sliding = false;
      }
    }
    return;
  }
  const double speed = b.vel.norm();
  if (speed <= 0.0) return;
  const Vec2 dir = b.vel * (1.0 / speed);
  double v = speed, left = dt_, travelled = 0.0;
  if (b.sliding) {
    // Slides down to the switch speed (possibly within this step), then rolls for the rest.
    const double t_switch = std::max(0.0, (v - b.switch_speed) / p.acc_slide);
    const double t = std::min(left, t_switch);
    travelled += (v - p.acc_slide * t / 2) * t;
    v -= p.acc_slide * t;
    left -= t;
    if (t_switch <= t) b.sliding = false;
  }
  if (!b.sliding && left > 0) {
    const double t = std::min(left, v / p.acc_roll);  // stops at v^2 / 2a
    travelled += (v - p.acc_roll * t / 2) * t;
    v -= p.acc_roll * t;
  }
  // Exact for piecewise constant deceleration.
  b.pos += dir * travelled;
  b.vel = dir * std::max(0.0, v);
  if (v <= 1e-12) {
    b.vel = {};
    b.sliding = false;
  }
}

void World::ball_walls() {
  const BallParams& p = config_.ball;
  Ball& b = ball_;
  const double wx = config_.field.wall_x() - p.radius;
  const double wy = config_.field.wall_y() - p.radius;
  if (std::abs(b.pos.x) > wx) {
    b.pos.x = std::copysign(2 * wx - std::abs(b.pos.x), b.pos.x);
    if (b.vel.x * b.pos.x > 0) b.vel.x = -b.vel.x * p.wall_restitution;
  }
  if (std::abs(b.pos.y) > wy) {
    b.pos.y = std::copysign(2 * wy - std::abs(b.pos.y), b.pos.y);
    if (b.vel.y * b.pos.y > 0) b.vel.y = -b.vel.y * p.wall_restitution;
  }
}

void World::ball_robots() {
  const RobotParams& rp = config_.robot;
  const BallParams& bp = config_.ball;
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
    }
    if (b.airborne() || dist > reach + rp.contact_margin) continue;
    const double off_front = std::abs(wrap_angle(std::atan2(n.y, n.x) - r.heading));
    if (off_front > rp.front_half_angle) continue;
    r.ball_contact = true;
    const RobotCommand& c = r.command;
    if (c.kick_speed > 0.0) {
      const double speed = std::min(c.kick_speed, rp.kick_speed_max);
      const double flat = speed * std::cos(c.kick_angle);
      b.vel = Vec2::polar(1.0, r.heading) * flat;
      b.vz = speed * std::sin(c.kick_angle);
      b.sliding = b.vz <= 0.0;
      b.switch_speed = bp.k_switch * flat;
      b.hops = 0;
      ++kicks_;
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
