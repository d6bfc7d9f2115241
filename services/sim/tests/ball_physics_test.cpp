// The sim's ball from its own physics: a flat kick slides, then rolls, switching at 1 / (1 + k)
// of the kick speed (5/7 for a solid sphere) with each phase decelerating as its friction says;
// a chip flies a parabola, lands where it says and hops lower each time until it rolls; the
// ball bounces off walls and robots keeping the restitution's share. The figures are the sim's
// own settings, never model/'s closed forms (the physics file's nominal ball is printed beside
// them for the record).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tiki/sim/world.hpp"

using namespace tiki::sim;

namespace {

constexpr double kPi = std::numbers::pi;

WorldConfig empty_field(double inertia_factor = 0.4) {
  WorldConfig c;
  c.robots_per_team = 0;
  c.ball_sim.inertia_factor = inertia_factor;
  return c;
}

// Blue 0 at `at` facing +x kicks a ball lying at its front; the world just after the kick step.
World kicked(const WorldConfig& config, Vec2 at, double speed, double elevation) {
  World w(config);
  EXPECT_TRUE(w.add_robot(Team::Blue, 0, at, 0.0));
  Robot* r = w.find(Team::Blue, 0);
  Ball ball;
  ball.pos = at + Vec2{config.robot.ball_at_dribbler(config.ball.radius) + 0.002, 0.0};
  w.set_ball(ball);
  r->command.kick_speed = speed;
  r->command.kick_angle = elevation;
  w.step();
  EXPECT_EQ(w.kicks(), 1u);
  r->command.kick_speed = 0.0;
  EXPECT_TRUE(w.remove_robot(Team::Blue, 0));  // out of the ball's way
  return w;
}

struct Sample {
  double t, speed;
  bool sliding;
};

class FlatKick : public testing::TestWithParam<double> {};

}  // namespace

TEST_P(FlatKick, SlidesThenRollsSwitchingAtTheInertiasShare) {
  const double k = GetParam();
  const WorldConfig config = empty_field(k);
  const double v0 = 3.0;  // rolls about 7 m: it stops before the far wall
  World w = kicked(config, {-5.0, 0.0}, v0, 0.0);
  EXPECT_TRUE(w.ball().sliding);
  std::vector<Sample> s;
  while (w.ball().vel.norm() > 0 && w.time() < 30) {
    s.push_back({w.time(), w.ball().vel.norm(), w.ball().sliding});
    w.step();
  }
  ASSERT_GT(s.size(), 100u);
  std::size_t sw = 0;
  while (sw < s.size() && s[sw].sliding) ++sw;
  ASSERT_LT(sw, s.size());
  // The switch: between the last sliding sample and the first rolling one.
  const double expected_switch = v0 / (1.0 + k);
  EXPECT_NEAR(s[sw].speed, expected_switch, 0.01 * v0);
  EXPECT_LE(s[sw].speed, expected_switch + 1e-9);
  EXPECT_GE(s[sw - 1].speed, expected_switch - 1e-9);
  for (std::size_t i = sw; i < s.size(); ++i) EXPECT_FALSE(s[i].sliding) << "slides again";

  const double g = config.ball.gravity;
  const double slide = (s[0].speed - s[sw - 1].speed) / (s[sw - 1].t - s[0].t);
  EXPECT_NEAR(slide, config.ball_sim.sliding_friction * g, 0.01 * slide);
  const std::size_t late = sw + (s.size() - sw) / 2;
  const double roll = (s[sw + 1].speed - s[late].speed) / (s[late].t - s[sw + 1].t);
  EXPECT_NEAR(roll, config.ball_sim.rolling_resistance * g, 0.01 * roll);
  RecordProperty("switch_share_x1000", static_cast<int>(std::lround(1000 * s[sw].speed / v0)));
  RecordProperty("slide_mmps2", static_cast<int>(std::lround(1000 * slide)));
  RecordProperty("roll_mmps2", static_cast<int>(std::lround(1000 * roll)));
  RecordProperty("nominal_slide_mmps2", static_cast<int>(std::lround(1000 * config.ball.acc_slide)));
  RecordProperty("nominal_roll_mmps2", static_cast<int>(std::lround(1000 * config.ball.acc_roll)));
  // It went straight and stopped.
  EXPECT_NEAR(w.ball().pos.y, 0.0, 1e-9);
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
}

// 0.4: a solid sphere (5/7); 0.3 and 0.55: mass nearer the centre, or the shell.
INSTANTIATE_TEST_SUITE_P(Sim, FlatKick, testing::Values(0.4, 0.3, 0.55));

TEST(Ball, BackSpinKickSlidesLonger) {
  WorldConfig config = empty_field();
  const double v0 = 4.0;
  const auto switch_time = [&](double spin) {
    config.robot_sim.kick_spin = spin;
    World w = kicked(config, {-5.0, 0.0}, v0, 0.0);
    const double t0 = w.time();
    while (w.ball().sliding && w.time() < 10) w.step();
    return w.time() - t0;
  };
  const double none = switch_time(0.0), back = switch_time(-0.5);
  const double rate = config.ball_sim.sliding_friction * config.ball.gravity *
                      (1.0 + 1.0 / config.ball_sim.inertia_factor);
  EXPECT_NEAR(none, v0 / rate, 0.006);
  EXPECT_NEAR(back, 1.5 * v0 / rate, 0.006);  // the slip starts at v + 0.5 v
}

TEST(Ball, ChipFliesLandsNearTheBallisticDistanceAndHopsLower) {
  const WorldConfig config = empty_field();
  const double v0 = 4.0, a = kPi / 4, g = config.ball.gravity;
  World w = kicked(config, {-5.0, 0.0}, v0, a);
  const Vec2 origin = w.ball().pos;
  double landing = -1.0;
  std::vector<double> apex;  // each flight's highest point
  double top = 0.0;
  int hops = 0;
  while (w.time() < 10 && (w.ball().airborne() || w.ball().vel.norm() > 0)) {
    w.step();
    if (w.ball().hops > hops) {
      hops = w.ball().hops;
      if (landing < 0) landing = (w.ball().pos - origin).norm();
      apex.push_back(top);
      top = 0.0;
    }
    top = std::max(top, w.ball().z);
  }
  const double ballistic = v0 * v0 * std::sin(2 * a) / g;
  EXPECT_NEAR(landing, ballistic, 0.01 * ballistic);
  ASSERT_GE(apex.size(), 3u) << "a 4 m/s chip hops at least twice";
  EXPECT_NEAR(apex[0], std::pow(v0 * std::sin(a), 2) / (2 * g), 0.005);
  const double e2 = std::pow(config.ball_sim.ground_restitution, 2);
  for (std::size_t i = 1; i < apex.size(); ++i) {
    EXPECT_LT(apex[i], apex[i - 1]) << "hop " << i;
    if (apex[i] > 0.01) {
      EXPECT_NEAR(apex[i], e2 * apex[i - 1], 0.1 * apex[i - 1]) << "hop " << i;
    }
  }
  EXPECT_FALSE(w.ball().airborne());
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
  EXPECT_NEAR(w.ball().pos.y, 0.0, 1e-9);
  RecordProperty("hops", hops);
}

TEST(Ball, BouncesOffAWallKeepingTheRestitution) {
  World w(empty_field());
  const double wx = wall_x(w.config().field) - w.config().ball.radius;
  Ball b;
  b.pos = {wx - 0.3, 1.0};
  b.vel = {2.0, 0.0};
  w.set_ball(b);  // rolling
  double before = 0.0;
  while (w.ball().vel.x > 0) {
    before = w.ball().vel.x;
    w.step();
  }
  const double e = w.config().ball_sim.wall_restitution;
  // Within one step's rolling deceleration of the speed it hit with.
  EXPECT_NEAR(-w.ball().vel.x, e * before, 0.01);
  EXPECT_LE(w.ball().pos.x, wx);
}

TEST(Ball, BouncesOffARobotsBodyAndFrontKeepingTheirRestitutions) {
  for (const bool front : {false, true}) {
    SCOPED_TRACE(front ? "front" : "round body");
    World w(empty_field());
    // Facing the ball with its front, or with its back.
    ASSERT_TRUE(w.add_robot(Team::Blue, 0, {1.0, 0.0}, front ? kPi : 0.0));
    Ball b;
    b.pos = {0.0, 0.0};
    b.vel = {2.0, 0.0};
    w.set_ball(b);
    double before = 0.0;
    while (w.ball().vel.x > 0 && w.time() < 2) {
      before = w.ball().vel.x;
      w.step();
    }
    const auto& c = w.config();
    const double e = front ? c.robot_sim.front_restitution : c.ball_sim.robot_restitution;
    // The robot stood still: the ball keeps e of its speed, less what the heavier body takes.
    const double mb = c.ball_sim.mass, mr = c.robot_sim.mass;
    const double expected = before * (e * mr - mb) / (mr + mb);
    EXPECT_NEAR(-w.ball().vel.x, expected, 0.01);
    const double surface = front ? c.robot.center_to_dribbler : c.robot.radius;  // the bar, in its mouth
    EXPECT_GE(1.0 - w.ball().pos.x, surface + c.ball.radius - 1e-9);
    EXPECT_EQ(w.last_touch().id, 0);
  }
}
