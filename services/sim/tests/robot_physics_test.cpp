// The sim's robots as bodies: a robot commanded to full speed accelerates no faster than its
// motors' force over its mass and reaches the top speed; two robots colliding head on exchange
// momentum with the bumpers' restitution and never overlap; a pushing robot is slowed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tiki/sim/world.hpp"

using namespace tiki::sim;

namespace {

WorldConfig empty_field() {
  WorldConfig c;
  c.robots_per_team = 0;
  return c;
}

}  // namespace

TEST(RobotPhysics, FullSpeedCommandAcceleratesWithinTheMotorsLimit) {
  World w(empty_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 0, {-5.0, 1.0}, 0.0));  // (the ball lies at the centre)
  Robot& r = *w.find(Team::Blue, 0);
  r.command.v1 = 10.0;  // beyond the top speed
  const auto& c = w.config();
  const double a_max = c.robot_sim.drive_force / c.robot_sim.mass;
  double t_reached = -1.0, prev = 0.0, a_seen = 0.0;
  for (int i = 0; i < 600; ++i) {
    w.step();
    a_seen = std::max(a_seen, (r.vel.norm() - prev) / w.dt());
    prev = r.vel.norm();
    if (t_reached < 0 && r.vel.norm() >= c.robot.max_speed - 1e-9) t_reached = w.time();
  }
  EXPECT_LE(a_seen, a_max + 1e-9);
  EXPECT_GT(a_seen, 0.99 * a_max);
  EXPECT_NEAR(r.vel.norm(), c.robot.max_speed, 1e-9);
  EXPECT_NEAR(t_reached, c.robot.max_speed / a_max, 2 * w.dt());
  // Braking is the brake force's.
  r.command.v1 = 0.0;
  w.step();
  EXPECT_NEAR((c.robot.max_speed - r.vel.norm()) / w.dt(), c.robot_sim.brake_force / c.robot_sim.mass,
              1e-6);
}

TEST(RobotPhysics, HeadOnCollisionExchangesMomentumWithoutOverlap) {
  World w(empty_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 0, {-1.0, 1.0}, 0.0));  // (the ball lies at the centre)
  ASSERT_TRUE(w.add_robot(Team::Yellow, 0, {0.0, 1.0}, 0.0));
  Robot& a = *w.find(Team::Blue, 0);
  Robot& b = *w.find(Team::Yellow, 0);
  a.vel = {2.0, 0.0};
  a.command.v1 = 2.0;  // at its set point: no motor force while it closes in
  const double m = w.config().robot_sim.mass, e = w.config().robot_sim.restitution;
  const double min_dist = 2 * w.config().robot.radius;
  bool hit = false;
  for (int i = 0; i < 400; ++i) {
    const double p_before = m * (a.vel.x + b.vel.x);
    const double a_before = a.vel.x;
    w.step();
    EXPECT_GE((b.pos - a.pos).norm(), min_dist - 1e-9) << "overlap at " << w.time() << " s";
    if (!hit && b.vel.x > 0) {
      hit = true;
      // Nothing else acted in that step: momentum is kept, and shared as the restitution says.
      EXPECT_NEAR(m * (a.vel.x + b.vel.x), p_before, 1e-9);
      EXPECT_NEAR(a.vel.x, a_before * (1 - e) / 2, 1e-9);
      EXPECT_NEAR(b.vel.x, a_before * (1 + e) / 2, 1e-9);
    }
  }
  EXPECT_TRUE(hit);
  // Both commanded at each other at full speed: they meet and push, never overlapping.
  a.pos = {-1.0, 1.0};
  b.pos = {1.0, 1.02};
  b.heading = std::numbers::pi;
  a.vel = b.vel = {};
  a.command.v1 = b.command.v1 = 3.0;
  for (int i = 0; i < 400; ++i) {
    w.step();
    EXPECT_GE((b.pos - a.pos).norm(), min_dist - 1e-9) << "overlap at " << w.time() << " s";
  }
}

TEST(RobotPhysics, APushingRobotIsSlowed) {
  World w(empty_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 0, {-0.5, 1.0}, 0.0));
  ASSERT_TRUE(w.add_robot(Team::Yellow, 0, {0.0, 1.0}, 0.0));  // stands, braking
  Robot& a = *w.find(Team::Blue, 0);
  const Robot& b = *w.find(Team::Yellow, 0);
  a.command.v1 = 1.0;
  for (int i = 0; i < 200; ++i) w.step();
  // The standing robot brakes harder than the pusher drives: the pusher comes to a halt.
  const auto& c = w.config().robot_sim;
  ASSERT_GT(c.brake_force, c.drive_force);
  EXPECT_LT(a.vel.norm(), 0.05);
  EXPECT_LT(b.vel.norm(), 0.05);
  EXPECT_GE((b.pos - a.pos).norm(), 2 * w.config().robot.radius - 1e-9);
}
