#include "ball_physics.hpp"

#include <algorithm>
#include <cmath>

namespace tiki::sim::ball_physics {

namespace {

// Slip and speed below these are none: the ball rolls, or lies still.
constexpr double kStillSpeed = 1e-9;

void push_ground(Ball& b, const Constants& c, Vec2 acc, double t) {
  b.pos += b.vel * t + acc * (0.5 * t * t);
  b.vel += acc * t;
  // The friction force at the contact point turns the ball: d(spin) = (r x F) / I.
  const double k = c.p.inertia_factor * c.radius;
  b.spin += Vec2{acc.y / k, -acc.x / k} * t;
}

// On the ground for `left` seconds.
void on_ground(Ball& b, const Constants& c, double left) {
  const double slide_acc = c.p.sliding_friction * c.gravity;
  const double roll_acc = c.p.rolling_resistance * c.gravity;
  // Friction F changes the slip by F/m (1 + 1/k): the contact point stops this much faster
  // than the centre.
  const double slip_rate = slide_acc * (1.0 + 1.0 / c.p.inertia_factor);
  while (left > 0) {
    const Vec2 u = slip(b, c.radius);
    const double u_norm = u.norm();
    if (u_norm > kStillSpeed) {
      const double t = std::min(left, u_norm / slip_rate);
      push_ground(b, c, u * (-slide_acc / u_norm), t);
      left -= t;
      if (left > 0) b.spin = rolling_spin(b.vel, c.radius);  // the slip ended in this step
      continue;
    }
    const double speed = b.vel.norm();
    if (speed <= kStillSpeed || roll_acc <= 0) {
      if (roll_acc > 0) b.vel = {};
      b.pos += b.vel * left;
      b.spin = rolling_spin(b.vel, c.radius);
      return;
    }
    const double t = std::min(left, speed / roll_acc);
    const Vec2 dir = b.vel * (1.0 / speed);
    b.pos += b.vel * t - dir * (0.5 * roll_acc * t * t);
    b.vel = t < left ? Vec2{} : b.vel - dir * (roll_acc * t);
    b.spin = rolling_spin(b.vel, c.radius);
    left -= t;
  }
}

// A landing with downward speed vn > 0.
void land(Ball& b, const Constants& c, double vn) {
  const double e = c.p.ground_restitution;
  const Vec2 u = slip(b, c.radius);
  const double u_norm = u.norm();
  if (u_norm > kStillSpeed) {
    // The horizontal impulse that would stop the slip, or what friction allows of it.
    const double stop = u_norm / (1.0 + 1.0 / c.p.inertia_factor);
    const double j = std::min(stop, c.p.sliding_friction * (1.0 + e) * vn);
    push_at_contact(b, c, u * (-j / u_norm));
  }
  b.z = 0.0;
  b.vz = e * vn;
  ++b.hops;
  if (b.vz < c.p.min_hop_speed) b.vz = 0.0;
}

// In the air until it lands or the step ends; returns the time left of the step.
double in_air(Ball& b, const Constants& c, double left) {
  const double g = c.gravity;
  while (left > 0 && b.airborne()) {
    // The later root of z + vz t - g t^2 / 2 = 0.
    const double t_land = (b.vz + std::sqrt(b.vz * b.vz + 2 * g * std::max(b.z, 0.0))) / g;
    if (t_land > left) {
      b.pos += b.vel * left;
      b.z = std::max(0.0, b.z + (b.vz - 0.5 * g * left) * left);
      b.vz -= g * left;
      return 0.0;
    }
    b.pos += b.vel * t_land;
    left -= t_land;
    land(b, c, g * t_land - b.vz);
  }
  return left;
}

}  // namespace

void push_at_contact(Ball& b, const Constants& c, Vec2 j) {
  b.vel += j;
  const double k = c.p.inertia_factor * c.radius;
  b.spin += Vec2{j.y / k, -j.x / k};
}

void advance(Ball& b, const Constants& c, double dt) {
  double left = dt;
  if (b.airborne()) left = in_air(b, c, left);
  if (!b.airborne() && left > 0) on_ground(b, c, left);
  b.sliding = !b.airborne() && slip(b, c.radius).norm() > kStillSpeed;
}

}  // namespace tiki::sim::ball_physics
