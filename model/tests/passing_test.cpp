// Passing power: a ball kicked at the computed speed is at the distance at the requested time.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tiki/model/ball_chip.hpp"
#include "tiki/model/passing.hpp"

using namespace tiki::model;

TEST(Passing, ExactInverseRoundTrip) {
  const BallParams b{};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> dist(0.3, 9.0), frac(0.05, 0.95);
  int ok = 0;
  for (int i = 0; i < 5000; ++i) {
    const double d = dist(rng);
    // A time the model can meet: between the fastest (6.5 m/s) arrival and the slowest stop.
    const double t_fast = FlatBall::kick(b, {}, 6.5, 0).time_at_distance(d);
    const double t_slow = FlatBall::kick(b, {}, 0.01 + std::sqrt(2 * 0.3 * d) / (5.0 / 7.0), 0).t_stop;
    if (!(t_fast < t_slow)) continue;
    const double t = t_fast + frac(rng) * (t_slow - t_fast);
    const auto k = pass_speed(b, d, t, 0.5, 6.5);
    if (!k.ok) continue;
    ++ok;
    const auto ball = FlatBall::kick(b, {}, k.speed, 0);
    EXPECT_NEAR(ball.time_at_distance(d), t, 0.01 * t) << "d=" << d << " t=" << t;
  }
  EXPECT_GT(ok, 4000);
}

TEST(Passing, LimitsAreReported) {
  const BallParams b{};
  // 8 m in 0.5 s is more than 6.5 m/s can do.
  const auto fast = pass_speed(b, 8.0, 0.5, 1.0, 6.5);
  EXPECT_FALSE(fast.ok);
  EXPECT_EQ(fast.speed, 6.5);
  // 1 m in 20 s: the ball would have to stop and wait.
  EXPECT_FALSE(pass_speed(b, 1.0, 20.0, 0.0, 6.5).ok);
  EXPECT_FALSE(pass_speed(b, 1.0, 0.0, 0.0, 6.5).ok);
}

TEST(Passing, PaperFormula) {
  const BallParams b{};
  const auto k = paper_pass_speed(b, 3.0, 1.5, 1.0, 6.5);
  ASSERT_TRUE(k.ok);
  EXPECT_NEAR(k.speed, (3.0 + 0.5 * 0.3 * 1.5 * 1.5) / 1.5 / (5.0 / 7.0), 1e-12);
  // It ignores the sliding phase: the exact inverse needs less speed for the same arrival.
  EXPECT_LT(pass_speed(b, 3.0, 1.5, 1.0, 6.5).speed, k.speed);
  EXPECT_FALSE(paper_pass_speed(b, 9.0, 0.8, 1.0, 6.5).ok);
}

TEST(Passing, ChipLandsAtTheDistance) {
  const BallParams b{};
  const double elev = std::numbers::pi / 4;
  for (double d = 0.5; d < 4.0; d += 0.25) {
    const auto k = chip_speed(b, d, elev, 0.5, 6.5);
    ASSERT_TRUE(k.ok) << d;
    EXPECT_NEAR(ChipBall::kick(b, {}, k.speed, elev, 0).first_landing_distance(), d, 1e-9);
  }
  EXPECT_FALSE(chip_speed(b, 6.0, elev, 0.5, 6.5).ok);  // needs 7.7 m/s
}
