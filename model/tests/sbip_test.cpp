// SBIP against a brute-force dense scan (0.1 ms steps) on 10,000 random scenes, flat and chip, with
// the field, the defense areas and minimum times; and the short windows a coarse step misses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tiki/model/sbip.hpp"

using namespace tiki::model;

namespace {

const BallParams kBall{};

// Whether the robot may take the ball at t, as the rules and the ball allow.
template <class Ball>
bool allowed(const Ball& ball, const Interceptor& r, const SbipLimitsT<double>& lim, double t,
             double robot_height) {
  if (t < lim.t_min || t > lim.t_max) return false;
  // Once out of the field, the ball stays out (a straight path leaves a rectangle once).
  const double s = ball.distance(t);
  const double s_out = lim.field.exit_distance(ball.origin, ball.dir, 1e3);
  if (s > s_out) return false;
  const Vec2 p = ball.position(t);
  if (!r.keeper && lim.field.in_defense_area(p)) return false;
  if constexpr (std::is_same_v<Ball, ChipBall>) {
    if (ball.height(t) >= robot_height) return false;
  }
  return true;
}

template <class Ball>
double brute_force(const Ball& ball, const Interceptor& r, const SbipLimitsT<double>& lim) {
  const double reach = r.reach(kBall);
  for (double t = lim.t_min; t <= lim.t_max; t += 1e-4) {
    if (allowed(ball, r, lim, t, r.params.height) &&
        sbip_detail::robot_time(r, reach, ball.position(t)) <= t) {
      return t;
    }
  }
  return never<double>();
}

}  // namespace

// SBIP and the scan agree on one scene (counted in found), or SBIP found a window shorter than the
// scan's step (counted in tiny, after checking it is real).
template <class Ball>
void compare(const Ball& ball, const Interceptor& r, const SbipLimitsT<double>& lim, int scene,
             int& found, int& tiny) {
  const auto got = sbip(ball, kBall, r, lim);
  const double want = brute_force(ball, r, lim);
  if (got.found && got.t < want - 1e-3) {
    ASSERT_TRUE(allowed(ball, r, lim, got.t, r.params.height)) << scene;
    ASSERT_LE(sbip_detail::robot_time(r, r.reach(kBall), ball.position(got.t)), got.t + 1e-9);
    ++tiny;
    return;
  }
  ASSERT_EQ(got.found, want < never<double>()) << "scene " << scene << " brute " << want
                                               << " sbip " << got.t;
  if (got.found) {
    ++found;
    ASSERT_NEAR(got.t, want, 1e-3) << "scene " << scene;
  }
}

TEST(Sbip, AgreesWithBruteForceOnRandomScenes) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> x(-6, 6), y(-4.5, 4.5), angle(-std::numbers::pi, std::numbers::pi),
      speed(0.5, 6.5), vel(-2, 2), unit(0, 1);
  SbipLimitsT<double> lim;
  lim.t_max = 3.0;
  int found = 0, tiny = 0;
  for (int i = 0; i < 10000; ++i) {
    Interceptor r;
    r.pos = {x(rng), y(rng)};
    r.vel = {vel(rng), vel(rng)};
    r.keeper = unit(rng) < 0.1;
    lim.t_min = unit(rng) < 0.2 ? 0.3 * unit(rng) : 0.0;
    const Vec2 origin{x(rng) * 0.8, y(rng) * 0.8};
    if (unit(rng) < 0.4) {
      compare(ChipBall::kick(kBall, origin, speed(rng), 0.2 + unit(rng), angle(rng)), r, lim, i, found,
              tiny);
    } else {
      compare(FlatBall::kick(kBall, origin, speed(rng), angle(rng)), r, lim, i, found, tiny);
    }
    if (HasFatalFailure()) return;
  }
  RecordProperty("intercepted", found);
  RecordProperty("tiny_windows", tiny);
  EXPECT_GT(found, 3000);
  EXPECT_LT(tiny, 50);
}

TEST(Sbip, FindsAShortWindowACoarseStepMisses) {
  // A fast ball passes by a robot that cannot react in time: its line cuts the robot's reach
  // (0.1115 m) 0.5 mm deep, a 21 mm chord, about 3.5 ms within reach.
  Interceptor r;
  r.params.reaction_time = 1.0;
  r.pos = {1.0, 0.111};
  const auto ball = FlatBall::kick(kBall, {0, 0}, 6.5, 0.0);
  SbipLimitsT<double> lim;
  const auto got = sbip(ball, kBall, r, lim);
  ASSERT_TRUE(got.found);
  EXPECT_NEAR(got.point.x, 1.0, 0.05);
  // A 1/60 s step samples the ball 0.1 m apart and steps over the window.
  bool coarse = false;
  for (double t = 0; t < 3; t += 1.0 / 60) {
    coarse = coarse || sbip_detail::robot_time(r, r.reach(kBall), ball.position(t)) <= t;
    if (coarse) break;
  }
  EXPECT_FALSE(coarse);
  EXPECT_NEAR(got.t, brute_force(ball, r, lim), 1e-3);
  double wa[4], wb[4];
  const int n = early_windows(ball, kBall, r, lim, wa, wb, 4);
  ASSERT_GE(n, 1);
  EXPECT_LT(wb[0] - wa[0], 0.01);
  EXPECT_NEAR(wa[0], got.t, 1e-9);
}

TEST(Sbip, RulesLimitWhereTheBallMayBeTaken) {
  Interceptor r;
  SbipLimitsT<double> lim;
  // Deep in their defense area, in a fast ball's way: only the keeper may take it there (the
  // others cannot get out in time to take it before it enters).
  r.pos = {5.7, 0.0};
  const auto ball = FlatBall::kick(kBall, {3.5, 0}, 6.0, 0.0);
  EXPECT_FALSE(sbip(ball, kBall, r, lim).found);
  r.keeper = true;
  const auto k = sbip(ball, kBall, r, lim);
  ASSERT_TRUE(k.found);
  EXPECT_GT(k.point.x, 4.2);
  // A ball out of the field cannot be taken: a robot behind the touch line waits in vain.
  r.keeper = false;
  r.pos = {3.0, 4.7};
  const auto out = FlatBall::kick(kBall, {0, 3.0}, 4.0, std::numbers::pi / 2);
  EXPECT_FALSE(sbip(out, kBall, r, lim).found);
  // A chip flies over a robot standing under its path; it is taken after it lands.
  r.pos = {0.5, 0.0};
  const auto chip = ChipBall::kick(kBall, {0, 0}, 3.0, std::numbers::pi / 4, 0.0);
  ASSERT_GT(chip.height(0.5 / chip.hop[0].vxy), r.params.height);  // over the robot's head
  const auto c = sbip(chip, kBall, r, lim);
  ASSERT_TRUE(c.found);
  EXPECT_LT(chip.height(c.t), r.params.height);
  EXPECT_GT(c.point.x, 0.5);
  // A ball at rest is taken when the robot gets there.
  const auto rest = FlatBall::from_state(kBall, {2, 1}, {0, 0}, 0);
  r.pos = {0, 1};
  const auto s = sbip(rest, kBall, r, lim);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.t, sbip_detail::robot_time(r, r.reach(kBall), {2, 1}), 1e-3);
}

TEST(Sbip, FloatAgreesWithDouble) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-4, 4), angle(-3, 3), speed(1, 6.5);
  const auto bf = kBall.as<float>();
  int compared = 0;
  for (int i = 0; i < 500; ++i) {
    Interceptor r;
    r.pos = {x(rng), x(rng) * 0.8};
    InterceptorT<float> rf;
    rf.pos = {static_cast<float>(r.pos.x), static_cast<float>(r.pos.y)};
    const double v = speed(rng), a = angle(rng);
    const auto d = sbip(FlatBall::kick(kBall, {}, v, a), kBall, r, SbipLimitsT<double>{});
    const auto f = sbip(FlatBallF::kick(bf, {}, static_cast<float>(v), static_cast<float>(a)), bf, rf,
                        SbipLimitsT<float>{});
    ASSERT_EQ(d.found, f.found) << i;
    if (d.found) {
      ++compared;
      EXPECT_NEAR(d.t, f.t, 2e-3) << i;
    }
  }
  EXPECT_GT(compared, 100);
}

// The distance bound's two forms are inverses: the farthest a robot gets in t, and the least time
// it needs for a distance, from rest, below and at its speed limit.
TEST(Sbip, MaxDistanceInvertsMinTime) {
  const RobotParams p{};
  for (const double s0 : {0.0, 1.0, p.max_speed, p.max_speed + 0.5}) {
    for (const double t : {0.0, 0.05, 0.3, 1.0, 2.5}) {
      const double d = sbip_detail::max_distance_in(p, s0, t);
      EXPECT_NEAR(sbip_detail::min_time_for_distance(p, s0, d), t, 1e-12) << s0 << " " << t;
    }
    EXPECT_LT(sbip_detail::max_distance_in(p, s0, -0.1), 0.0);
  }
}
