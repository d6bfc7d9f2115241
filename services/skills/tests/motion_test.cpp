// Motion: a robot driven by its commands (integrated here, ideally) reaches its target and stops;
// frames and limits are honoured; a keep-off circle is driven round.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tiki/skills/motion.hpp"

using namespace tiki;

namespace {

struct Driven {
  tiki_msg_RobotState end;
  double top_speed = 0;
  double closest_ball = 1e9;
};

// Follows commands as an ideal robot would, for `seconds`.
Driven drive(const skills::Settings& s, tiki_msg_RobotState r, const skills::Drive& d, model::Vec2 ball,
          double seconds) {
  skills::Motion m(s);
  const model::Field field;
  const double dt = 1.0 / 60;
  Driven run;
  for (double t = 0; t < seconds; t += dt) {
    auto c = m.drive(r, d, ball, field, t, dt);
    const double co = std::cos(r.orientation), so = std::sin(r.orientation);
    const double vx = co * c.vel_forward - so * c.vel_left, vy = so * c.vel_forward + co * c.vel_left;
    run.top_speed = std::max(run.top_speed, std::hypot(vx, vy));
    r.pos.x += vx * dt;
    r.pos.y += vy * dt;
    r.orientation += c.vel_angular * dt;
    run.closest_ball = std::min(run.closest_ball, std::hypot(r.pos.x - ball.x, r.pos.y - ball.y));
  }
  run.end = r;
  return run;
}

}  // namespace

TEST(Motion, ReachesTargetWithinLimits) {
  const skills::Settings s;
  tiki_msg_RobotState r{};
  r.orientation = 1.0;  // not facing the way it drives: the robot frame matters
  skills::Drive d;
  d.target = {2.0, -1.0};
  d.heading = -0.5;
  const Driven run = drive(s, r, d, {0, 3}, 4.0);
  EXPECT_NEAR(run.end.pos.x, 2.0, 0.02);
  EXPECT_NEAR(run.end.pos.y, -1.0, 0.02);
  EXPECT_LE(run.top_speed, s.robot.max_speed + 1e-9);  // the physics file's top speed
  EXPECT_NEAR(std::remainder(run.end.orientation + 0.5, 2 * std::numbers::pi), 0.0, 0.02);
}

TEST(Motion, SpeedCapIsRespected) {
  const skills::Settings s;
  skills::Drive d;
  d.target = {5, 0};
  d.max_speed = 1.5;
  EXPECT_LE(drive(s, {}, d, {0, 3}, 3.0).top_speed, 1.5 + 1e-9);
}

TEST(Motion, DrivesRoundTheKeepOffCircle) {
  const skills::Settings s;
  tiki_msg_RobotState r{};
  r.pos = {-1.0, 0.01};
  skills::Drive d;
  d.target = {1.0, 0.0};
  d.keep_off = 0.4;
  const Driven run = drive(s, r, d, {0, 0}, 4.0);
  EXPECT_GE(run.closest_ball, 0.4 - 0.01);
  EXPECT_NEAR(run.end.pos.x, 1.0, 0.02);
}
