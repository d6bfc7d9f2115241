// The ball's own equations of motion (private to the simulator): a sphere of mass m, radius r
// and moment of inertia k m r^2 with a velocity and a spin. On the ground, while its contact
// point slips, Coulomb friction mu m g acts against the slip: it brakes the ball and spins it
// up until the contact point is at rest; then it rolls and rolling resistance brakes it. The
// two phases, their decelerations and the switch (at 1 / (1 + k) of a spinless kick's speed,
// 5/7 for a solid sphere) come out of these equations, not out of model/'s ball. In the air it
// flies under gravity (air drag on a golf ball at these speeds is under 1% of its weight) and
// each landing is an impulse: the vertical speed keeps the ground's restitution, and friction
// (at most mu times the normal impulse) works on the slip, so a spinless chip loses horizontal
// speed at its first landing and hardly any at later ones.
#pragma once

#include "tiki/sim/world.hpp"

namespace tiki::sim::ball_physics {

struct Constants {
  const SimBallParams& p;
  double radius;   // m
  double gravity;  // m/s^2
};

// Velocity of the ball's lowest point over the ground: zero when it rolls.
inline Vec2 slip(const Ball& b, double radius) {
  return {b.vel.x - radius * b.spin.y, b.vel.y + radius * b.spin.x};
}

// The spin that makes a ball moving at `vel` roll.
inline Vec2 rolling_spin(Vec2 vel, double radius) { return {-vel.y / radius, vel.x / radius}; }

// Advances the ball by dt: flight and landings (at their time within the step), then sliding
// and rolling on the ground. Updates sliding and hops.
void advance(Ball& b, const Constants& c, double dt);

// A horizontal impulse per unit mass `j` (m/s) applied at the contact point with the ground:
// it changes the velocity by j and the spin accordingly.
void push_at_contact(Ball& b, const Constants& c, Vec2 j);

}  // namespace tiki::sim::ball_physics
