// The ball models against their formulas, against a numerical integration, and against themselves
// (phase switch, from-kick vs from-state, stop, inverse).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tiki/model/ball_chip.hpp"
#include "tiki/model/ball_flat.hpp"

using namespace tiki::model;

namespace {
const BallParams kBall{};  // slide 3, roll 0.3, k 5/7
}

TEST(FlatBall, AnalyticPhasesAndStop) {
  const auto b = FlatBall::kick(kBall, {0, 0}, 5.0, 0.0);
  const double vs = 5.0 * 5.0 / 7.0;
  EXPECT_NEAR(b.t_switch, (5.0 - vs) / 3.0, 1e-12);
  EXPECT_NEAR(b.s_switch, (25.0 - vs * vs) / 6.0, 1e-12);
  EXPECT_NEAR(b.t_stop, b.t_switch + vs / 0.3, 1e-12);
  EXPECT_NEAR(b.s_stop, b.s_switch + vs * vs / 0.6, 1e-12);
  EXPECT_TRUE(b.sliding_at(0.1));
  EXPECT_FALSE(b.sliding_at(b.t_switch + 0.01));
  // Infinite time: the stop point, at rest.
  EXPECT_NEAR(b.position(1e9).x, b.s_stop, 1e-9);
  EXPECT_EQ(b.speed(1e9), 0.0);
  EXPECT_NEAR(b.stop_point().x, b.s_stop, 1e-12);
}

TEST(FlatBall, MatchesNumericalIntegration) {
  const auto b = FlatBall::kick(kBall, {1, 2}, 6.0, 0.7);
  double s = 0, v = 6.0;
  const double dt = 1e-5;
  for (double t = 0; t < 15; t += dt) {
    const double a = v > 6.0 * kBall.k_switch ? kBall.acc_slide : kBall.acc_roll;
    const double v_next = std::max(0.0, v - a * dt);
    s += 0.5 * (v + v_next) * dt;
    v = v_next;
    if (std::fmod(t, 0.25) < dt) {
      EXPECT_NEAR(b.distance(t + dt), s, 2e-4) << "t=" << t;
    }
  }
}

TEST(FlatBall, ContinuousAtTheSwitchAndNeverBackwards) {
  const auto b = FlatBall::kick(kBall, {0, 0}, 4.0, 1.0);
  const double e = 1e-9;
  EXPECT_NEAR(b.distance(b.t_switch - e), b.distance(b.t_switch + e), 1e-8);
  EXPECT_NEAR(b.speed(b.t_switch - e), b.speed(b.t_switch + e), 1e-8);
  double last = -1;
  for (double t = 0; t < 20; t += 0.01) {
    EXPECT_GE(b.distance(t), last);
    last = b.distance(t);
  }
}

TEST(FlatBall, FromStateAgreesWithFromKick) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(0.5, 6.5), angle(-3, 3), when(0, 8);
  for (int i = 0; i < 1000; ++i) {
    const auto k = FlatBall::kick(kBall, {0.5, -1}, speed(rng), angle(rng));
    const double tau = when(rng);
    const auto s = FlatBall::from_state(kBall, k.position(tau), k.velocity(tau), k.v_switch);
    for (double t : {0.0, 0.1, 0.7, 2.0, 30.0}) {
      EXPECT_NEAR((s.position(t) - k.position(tau + t)).norm(), 0.0, 1e-9);
      EXPECT_NEAR(s.speed(t), k.speed(tau + t), 1e-9);
    }
  }
}

TEST(FlatBall, TimeAtDistanceInvertsDistance) {
  const auto b = FlatBall::kick(kBall, {0, 0}, 6.5, 0.0);
  for (double s = 0.01; s < b.s_stop; s += 0.37) {
    EXPECT_NEAR(b.distance(b.time_at_distance(s)), s, 1e-9) << s;
  }
  EXPECT_EQ(b.time_at_distance(b.s_stop + 0.01), never<double>());
  const auto rest = FlatBall::from_state(kBall, {1, 1}, {0, 0}, 0);
  EXPECT_EQ(rest.time_at_distance(0.1), never<double>());
  EXPECT_EQ(rest.position(3.0).x, 1.0);
}

TEST(FlatBall, FloatAgreesWithDouble) {
  const auto d = FlatBall::kick(kBall, {0, 0}, 5.5, 0.3);
  const auto f = FlatBallF::kick(kBall.as<float>(), {0, 0}, 5.5f, 0.3f);
  for (double t = 0; t < 15; t += 0.5) {
    EXPECT_NEAR(f.distance(static_cast<float>(t)), d.distance(t), 1e-4);
  }
}

TEST(ChipBall, HandComputedHopsAndLanding) {
  // 4 m/s at 45 degrees: v_xy = v_z = 2.828 m/s.
  const auto c = ChipBall::kick(kBall, {0, 0}, 4.0, std::numbers::pi / 4, 0.0);
  const double g = 9.81, vz = 4.0 / std::sqrt(2.0);
  EXPECT_NEAR(c.first_landing_time(), 2 * vz / g, 1e-12);
  EXPECT_NEAR(c.first_landing_distance(), 16.0 / g, 1e-12);  // v^2 sin(2a) / g
  // Hops: vz 2.83 -> 1.41 (apex 0.10 m) -> 0.71 (0.025 m) -> 0.35 (0.006 m < 0.01 m: rolls).
  ASSERT_EQ(c.hops, 3);
  EXPECT_NEAR(c.hop[1].vz, vz * 0.5, 1e-12);
  EXPECT_NEAR(c.hop[1].vxy, vz * 0.75, 1e-12);
  EXPECT_NEAR(c.hop[2].vxy, vz * 0.75 * 0.95, 1e-12);
  const double s_roll = vz * (2 * vz / g) + 0.75 * vz * (vz / g) + 0.75 * 0.95 * vz * (0.5 * vz / g);
  EXPECT_NEAR(c.s_roll, s_roll, 1e-12);
  EXPECT_NEAR(c.roll.v0, vz * 0.75 * 0.95 * 0.95, 1e-12);
  // Apex of the first flight, and on the ground between hops.
  EXPECT_NEAR(c.height(vz / g), vz * vz / (2 * g), 1e-12);
  EXPECT_NEAR(c.height(c.first_landing_time()), 0.0, 1e-9);
  EXPECT_NEAR(c.distance(1e9), c.s_stop(), 1e-9);
}

TEST(ChipBall, TouchWindowsAndInverse) {
  const auto c = ChipBall::kick(kBall, {0, 0}, 4.0, std::numbers::pi / 4, 0.0);
  double a[4], b[4];
  const int n = c.touch_windows(0.15, a, b, 4);
  // Only the first flight rises above 0.15 m (apex 0.41 m; the second is 0.10 m).
  ASSERT_EQ(n, 2);
  const double vz = 4.0 / std::sqrt(2.0), g = 9.81, root = std::sqrt(vz * vz - 2 * g * 0.15);
  EXPECT_NEAR(b[0], (vz - root) / g, 1e-12);
  EXPECT_NEAR(a[1], (vz + root) / g, 1e-12);
  EXPECT_EQ(b[1], never<double>());
  EXPECT_NEAR(c.height(b[0]), 0.15, 1e-9);
  for (double s = 0.05; s < c.s_stop(); s += 0.21) {
    EXPECT_NEAR(c.distance(c.time_at_distance(s)), s, 1e-9);
  }
  double last = -1;
  for (double t = 0; t < 20; t += 0.003) {
    EXPECT_GE(c.distance(t), last);
    last = c.distance(t);
  }
}
