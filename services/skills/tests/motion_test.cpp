// Motion: a robot driven by its commands (integrated here) reaches its target and stops; frames and
// limits are honoured; stale intents stop the robot.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tiki/skills/motion.hpp"

using namespace tiki;

namespace {

tiki_msg_RobotIntent go_to(double x, double y, double t) {
  tiki_msg_RobotIntent i{};
  i.kind = tiki_msg_INTENT_GO_TO;
  i.target = {x, y};
  i.t_issued = t;
  return i;
}

// Follows commands as an ideal robot would, for `seconds`; returns the final state.
tiki_msg_RobotState drive(skills::Motion& m, tiki_msg_RobotState r, tiki_msg_RobotIntent in,
                          tiki_msg_BallState ball, double seconds, double* top_speed = nullptr) {
  const double dt = 1.0 / 60;
  for (double t = 0; t < seconds; t += dt) {
    in.t_issued = t;
    auto c = m.command(r, in, ball, t, dt);
    const double co = std::cos(r.orientation), so = std::sin(r.orientation);
    const double vx = co * c.vel_forward - so * c.vel_left, vy = so * c.vel_forward + co * c.vel_left;
    if (top_speed != nullptr) *top_speed = std::max(*top_speed, std::hypot(vx, vy));
    r.pos.x += vx * dt;
    r.pos.y += vy * dt;
    r.orientation += c.vel_angular * dt;
  }
  return r;
}

}  // namespace

TEST(Motion, ReachesTargetWithinLimits) {
  skills::Motion m;
  tiki_msg_RobotState r{};
  r.orientation = 1.0;  // not facing the way it drives: the robot frame matters
  tiki_msg_BallState ball{};
  ball.pos = {0, 3};
  double top = 0;
  auto end = drive(m, r, go_to(2.0, -1.0, 0), ball, 4.0, &top);
  EXPECT_NEAR(end.pos.x, 2.0, 0.02);
  EXPECT_NEAR(end.pos.y, -1.0, 0.02);
  EXPECT_LE(top, model::RobotParams{}.max_speed + 1e-9);  // the physics file's top speed
  // It turned to face the ball.
  EXPECT_NEAR(std::remainder(end.orientation - std::atan2(3.0 - end.pos.y, -end.pos.x),
                             2 * std::numbers::pi), 0.0, 0.05);
}

TEST(Motion, GetBallStopsJustShortOfIt) {
  skills::Motion m;
  tiki_msg_RobotState r{};
  r.pos = {-1, 0};
  tiki_msg_BallState ball{};
  ball.pos = {1, 0.5};
  tiki_msg_RobotIntent in{};
  in.kind = tiki_msg_INTENT_GET_BALL;
  auto end = drive(m, r, in, ball, 4.0);
  const double d = std::hypot(end.pos.x - 1, end.pos.y - 0.5);
  const skills::Limits lim;
  EXPECT_NEAR(d, lim.robot.radius + lim.ball.radius + lim.ball_gap, 0.02);
}

TEST(Motion, StopSpeedIsRespectedAndStaleIntentsStop) {
  skills::Motion m;
  tiki_msg_RobotState r{};
  tiki_msg_BallState ball{};
  auto in = go_to(5, 0, 0);
  in.max_speed = 1.5;
  double top = 0;
  drive(m, r, in, ball, 3.0, &top);
  EXPECT_LE(top, 1.5 + 1e-9);
  auto c = m.command(r, go_to(5, 0, 0.0), ball, 2.0, 0.016);  // issued 2 s ago
  EXPECT_EQ(c.vel_forward, 0.0);
  EXPECT_EQ(c.vel_left, 0.0);
  EXPECT_EQ(c.vel_angular, 0.0);
}
