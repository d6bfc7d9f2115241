// Contacts, resolved after each step's motion: the overlap is undone along the contact normal
// and the closing speed along it is reversed, keeping the restitution's share, by an impulse
// that conserves momentum between the two bodies (a wall does not move). Contacts closing slower
// than bounce_min_speed do not bounce, so a body pressed on another rests on it. Robots are
// round for each other and the walls; for the ball a robot has its flat front and the mouth of
// its dribbler bar too (body.hpp). No friction along the contact: impulses pass through the centres, so they
// change no robot's turning and no ball's spin (the ball's spin then no longer matches its
// velocity, and it slides until the carpet makes it roll again).
#include <algorithm>
#include <cmath>

#include "body.hpp"
#include "tiki/sim/world.hpp"

namespace tiki::sim {

namespace {

Vec2 normal_between(Vec2 a, Vec2 b, Vec2 fallback) {
  const Vec2 d = b - a;
  const double n = d.norm();
  return n > 1e-12 ? d * (1.0 / n) : fallback;
}

// The share of the closing speed a contact gives back.
double restitution(double e, double closing, double min_speed) {
  return closing > min_speed ? e : 0.0;
}

// Velocity v hitting a fixed wall whose normal n points away from it.
void bounce_off_wall(Vec2& v, Vec2 n, double e, double min_speed) {
  const double into = -v.dot(n);
  if (into > 0) v += n * (into * (1.0 + restitution(e, into, min_speed)));
}

}  // namespace

void World::keep_inside(Robot& r) const {
  const double e = config_.robot_sim.restitution;
  const double min_speed = config_.bounce_min_speed;
  const double wx = wall_x(config_.field) - r.spec.radius;
  const double wy = wall_y(config_.field) - r.spec.radius;
  if (std::abs(r.pos.x) > wx) {
    r.pos.x = std::copysign(wx, r.pos.x);
    bounce_off_wall(r.vel, {r.pos.x > 0 ? -1.0 : 1.0, 0.0}, e, min_speed);
  }
  if (std::abs(r.pos.y) > wy) {
    r.pos.y = std::copysign(wy, r.pos.y);
    bounce_off_wall(r.vel, {0.0, r.pos.y > 0 ? -1.0 : 1.0}, e, min_speed);
  }
  for (const GoalWall& w : goal_walls_) {
    const Vec2 q = w.closest(r.pos);
    const double reach = w.radius + r.spec.radius;
    if ((r.pos - q).norm() >= reach) continue;
    const Vec2 n = normal_between(q, r.pos, Vec2{r.pos.x > 0 ? -1.0 : 1.0, 0.0});
    r.pos = q + n * reach;
    bounce_off_wall(r.vel, n, e, min_speed);
  }
}

void World::collide_robots() {
  const double e = config_.robot_sim.restitution;
  const double m = config_.robot_sim.mass;  // every robot alike: the impulse splits evenly
  // A few passes settle a cluster; each pass separates every overlapping pair.
  for (int pass = 0; pass < 4; ++pass) {
    bool touched = false;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      for (std::size_t j = i + 1; j < robots_.size(); ++j) {
        Robot& a = robots_[i];
        Robot& b = robots_[j];
        const double d = (b.pos - a.pos).norm();
        const double min_dist = a.spec.radius + b.spec.radius;
        if (d >= min_dist) continue;
        const Vec2 n = normal_between(a.pos, b.pos, Vec2{1.0, 0.0});
        a.pos -= n * ((min_dist - d) / 2);
        b.pos += n * ((min_dist - d) / 2);
        const double closing = (a.vel - b.vel).dot(n);
        if (closing > 0) {
          const double impulse =
              (1.0 + restitution(e, closing, config_.bounce_min_speed)) * closing / (2.0 / m);
          a.vel -= n * (impulse / m);
          b.vel += n * (impulse / m);
        }
        touched = true;
      }
    }
    for (auto& r : robots_) keep_inside(r);  // a push never goes through a wall
    if (!touched) break;
  }
}

void World::ball_walls() {
  const double e = config_.ball_sim.wall_restitution;
  Ball& b = ball_;
  const double wx = wall_x(config_.field) - config_.ball.radius;
  const double wy = wall_y(config_.field) - config_.ball.radius;
  if (std::abs(b.pos.x) > wx) {
    b.pos.x = std::copysign(2 * wx - std::abs(b.pos.x), b.pos.x);
    bounce_off_wall(b.vel, {b.pos.x > 0 ? -1.0 : 1.0, 0.0}, e, config_.bounce_min_speed);
  }
  if (std::abs(b.pos.y) > wy) {
    b.pos.y = std::copysign(2 * wy - std::abs(b.pos.y), b.pos.y);
    bounce_off_wall(b.vel, {0.0, b.pos.y > 0 ? -1.0 : 1.0}, e, config_.bounce_min_speed);
  }
}

// The goals' walls and posts: a wall's inside keeps goal_restitution of the speed into it and
// loses goal_friction of the speed along it (the rules' damping material); its outside and the
// posts act as the field's walls. A ball above the goal's height flies over.
void World::ball_goals() {
  Ball& b = ball_;
  if (b.z > config_.goal.height) return;
  for (const GoalWall& w : goal_walls_) {
    const Vec2 q = w.closest(b.pos);
    const double reach = w.radius + config_.ball.radius;
    if ((b.pos - q).norm() >= reach) continue;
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
      b.spin = b.spin * (1.0 - config_.ball_sim.goal_friction);  // the material grips it
    } else {
      bounce_off_wall(b.vel, n, config_.ball_sim.wall_restitution, config_.bounce_min_speed);
    }
  }
}

// The ball against the body (body.hpp: round, the flat front, the mouth and its bar). The ball's
// centre is pushed out to a ball radius from the nearest point of it.
bool World::ball_robot(Robot& r) {
  const SimRobotParams& rs = config_.robot_sim;
  const double ball_r = config_.ball.radius;
  Ball& b = ball_;
  if (b.z > r.spec.height) return false;  // flies over
  const Vec2 p = (b.pos - r.pos).rotated(-r.heading);  // in the robot's frame, +x ahead
  const Body::Contact c = Body(r.spec, rs).touch(p, ball_r);
  if (c.gap < 0) {
    const Vec2 n = c.normal.rotated(r.heading);
    b.pos += n * -c.gap;
    // The body's velocity where the ball touches it, turning included.
    const Vec2 arm = b.pos - n * ball_r - r.pos;
    const Vec2 v_body = r.vel + Vec2{-arm.y, arm.x} * r.angular;
    const double closing = -(b.vel - v_body).dot(n);
    if (closing > 0) {
      const double e = restitution(c.round ? config_.ball_sim.robot_restitution : rs.front_restitution,
                                   closing, config_.bounce_min_speed);
      const double impulse = (1.0 + e) * closing / (1.0 / config_.ball_sim.mass + 1.0 / rs.mass);
      b.vel += n * (impulse / config_.ball_sim.mass);
      r.vel -= n * (impulse / rs.mass);
    }
    last_touch_ = {r.team, r.id};
  }
  return !b.airborne() && c.bar_gap <= rs.contact_margin;
}

}  // namespace tiki::sim
