// The sim's ball is model/'s ball, the one every predicting process uses: a robot's flat kick,
// stepped at the sim's rate, passes where model::FlatBall says and stops where it says; a chip
// lands, hops and rolls out where model::ChipBall says. With the physics file's ball, with
// another ball and at another step rate, so the numbers come from the parameters, not copies.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>

#include "tiki/common/physics.hpp"
#include "tiki/model/ball_chip.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/sim/world.hpp"

using namespace tiki::sim;
namespace model = tiki::model;

namespace {

struct Case {
  std::string name;
  model::BallParams ball;
  double step_hz;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

model::BallParams other_ball() {
  model::BallParams b = tiki::load_physics().ball;
  b.acc_slide *= 1.6;
  b.acc_roll *= 1.3;
  b.k_switch *= 0.85;
  b.chip_damping_xy_first *= 0.9;
  b.chip_damping_xy_others *= 0.95;
  b.chip_damping_z *= 0.8;
  b.chip_min_hop_height *= 2.0;
  return b;
}

class BallModel : public testing::TestWithParam<Case> {
 protected:
  BallModel() {
    config.robots_per_team = 0;
    config.robot = tiki::load_physics().ours;
    config.ball = GetParam().ball;
    config.step_hz = GetParam().step_hz;
  }

  // Blue 0 at `at` facing +x kicks a ball lying at its front; the world just after the kick step.
  World kicked(Vec2 at, double speed, double elevation) {
    World w(config);
    EXPECT_TRUE(w.add_robot(Team::Blue, 0, at, 0.0));
    Robot* r = w.find(Team::Blue, 0);
    Ball ball;
    ball.pos = at + Vec2{config.robot.radius + config.ball.radius + 0.002, 0.0};
    w.set_ball(ball);
    r->command.kick_speed = speed;
    r->command.kick_angle = elevation;
    w.step();
    EXPECT_EQ(w.kicks(), 1u);
    r->command.kick_speed = 0.0;
    return w;
  }

  WorldConfig config;
};

// Steps until `t` seconds after `t0` (the time of the kick step), at the world's own rate; returns
// the time since t0 it got to (the first step at or after t).
double run_to(World& w, double t0, double t) {
  while (w.time() - t0 < t - 1e-9) w.step();
  return w.time() - t0;
}

}  // namespace

TEST_P(BallModel, FlatKickPassesAndStopsWhereTheModelSays) {
  const model::BallParams& b = config.ball;
  // A kick that rolls about 7 m (the stop distance grows with the speed squared).
  const double speed =
      std::min(b.max_speed, std::sqrt(7.0 / model::FlatBall::kick(b, {}, 1.0, 0.0).s_stop));
  World w = kicked({-5.5, 1.0}, speed, 0.0);
  const double t0 = w.time();
  const Vec2 origin = w.ball().pos;
  const model::FlatBall m = model::FlatBall::kick(b, origin, speed, 0.0);
  ASSERT_LT(m.stop_point().x, wall_x(config.field) - b.radius) << "the kick must stop inside";
  EXPECT_TRUE(w.ball().sliding);

  for (const double at : {0.5, 1.0, 2.0}) {
    const double t = run_to(w, t0, at);
    const double tol = 0.02 * m.distance(t);
    EXPECT_NEAR(w.ball().pos.x, m.position(t).x, tol) << "at " << t << " s";
    EXPECT_NEAR(w.ball().pos.y, m.position(t).y, tol) << "at " << t << " s";
    EXPECT_NEAR(w.ball().vel.norm(), m.speed(t), 0.02 * m.speed(t)) << "at " << t << " s";
    EXPECT_EQ(w.ball().sliding, m.sliding_at(t)) << "at " << t << " s";
  }
  // Still rolling just before the model's stop, at rest once it passed.
  run_to(w, t0, 0.98 * m.t_stop);
  EXPECT_GT(w.ball().vel.norm(), 0.0);
  run_to(w, t0, m.t_stop + 0.5);
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
  EXPECT_NEAR((w.ball().pos - origin).norm(), m.s_stop, 0.02 * m.s_stop);
  EXPECT_NEAR(w.ball().pos.y, origin.y, 1e-9);
}

TEST_P(BallModel, ChipLandsHopsAndRollsOutWhereTheModelSays) {
  const model::BallParams& b = config.ball;
  const double speed = 4.0, elevation = std::numbers::pi / 4;
  World w = kicked({-5.5, -1.0}, speed, elevation);
  const double t0 = w.time();
  const Vec2 origin = w.ball().pos;
  const model::ChipBall m = model::ChipBall::kick(b, origin, speed, elevation, 0.0);
  ASSERT_LT(m.stop_point().x, wall_x(config.field) - b.radius) << "the chip must stop inside";

  // Mid-flight: as high as the parabola says.
  const double apex = m.height(0.5 * m.first_landing_time());
  const double t_mid = run_to(w, t0, 0.5 * m.first_landing_time());
  EXPECT_NEAR(w.ball().z, m.height(t_mid), 0.02 * apex);
  // The first landing: between the last step in the air and the first on the ground.
  double before = 0.0, t_before = 0.0;
  while (w.ball().hops == 0 && w.time() - t0 < 10.0) {
    before = (w.ball().pos - origin).norm();
    t_before = w.time() - t0;
    w.step();
  }
  ASSERT_EQ(w.ball().hops, 1);
  const double after = (w.ball().pos - origin).norm(), t_after = w.time() - t0;
  const double d = m.first_landing_distance();
  EXPECT_NEAR(after, d, 0.02 * d);
  EXPECT_LE(before, d + 1e-9);
  EXPECT_GE(after, d - 1e-9);
  EXPECT_LE(t_before, m.first_landing_time() + 1e-9);
  EXPECT_GE(t_after, m.first_landing_time() - 1e-9);

  // The hops, and the roll after them.
  for (const double at : {1.0, 2.0}) {
    const double t = run_to(w, t0, at);
    EXPECT_NEAR((w.ball().pos - origin).norm(), m.distance(t), 0.02 * m.distance(t))
        << "at " << t << " s";
    EXPECT_NEAR(w.ball().z, m.height(t), 0.02 * apex) << "at " << t << " s";
  }
  EXPECT_EQ(w.ball().hops, m.hops);
  run_to(w, t0, m.t_stop() + 0.5);
  EXPECT_FALSE(w.ball().airborne());
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
  EXPECT_NEAR((w.ball().pos - origin).norm(), m.s_stop(), 0.02 * m.s_stop());
}

INSTANTIATE_TEST_SUITE_P(
    Sim, BallModel,
    testing::Values(Case{"physics_file", tiki::load_physics().ball, 200.0},
                    Case{"other_ball", other_ball(), 200.0},
                    Case{"physics_file_at_73Hz", tiki::load_physics().ball, 73.0}),
    [](const testing::TestParamInfo<Case>& p) { return p.param.name; });
