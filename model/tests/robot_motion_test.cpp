// Robot motion: 1-D profiles against hand-computed cases, 2-D trajectories against the limits,
// and time_to_reach against a brute-force simulation of its control law.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tiki/model/robot_motion.hpp"

namespace tiki::model {
namespace {

const RobotParams kRobot{};  // 3 m/s, 3 m/s^2 speeding up, 5 m/s^2 braking, 0.1 s reaction

Trajectory1D<double> make1d(double x0, double v0, double target) {
  return Trajectory1D<double>::make(x0, v0, target, kRobot.max_speed, kRobot.max_accel,
                                    kRobot.max_brake);
}

// Rest-to-rest over d with a = 3, b = 5 (no speed limit reached): peak v^2 = 2abd / (a + b).
double triangle_time(double d) {
  const double a = kRobot.max_accel, b = kRobot.max_brake;
  const double vp = std::sqrt(2 * a * b * d / (a + b));
  return vp / a + vp / b;
}

TEST(Trajectory1D, RestToRestShortIsATriangle) {
  const auto tr = make1d(0, 0, 1);
  const double vp = std::sqrt(2 * 3.0 * 5.0 * 1.0 / 8.0);  // 1.936 m/s < 3
  EXPECT_NEAR(tr.duration(), vp / 3 + vp / 5, 1e-12);
  EXPECT_NEAR(tr.velocity(vp / 3), vp, 1e-12);  // top speed when acceleration ends
  EXPECT_DOUBLE_EQ(tr.acceleration(0.1), 3.0);
  EXPECT_DOUBLE_EQ(tr.acceleration(vp / 3 + 0.1), -5.0);
  EXPECT_DOUBLE_EQ(tr.position(tr.duration()), 1.0);
  EXPECT_EQ(tr.velocity(tr.duration()), 0.0);
}

TEST(Trajectory1D, RestToRestLongIsATrapezoid) {
  // Accelerate 1 s (1.5 m), brake 0.6 s (0.9 m), cruise the other 3.6 m at 3 m/s: 1.2 s.
  const auto tr = make1d(0, 0, 6);
  EXPECT_NEAR(tr.duration(), 1.0 + 1.2 + 0.6, 1e-12);
  EXPECT_NEAR(tr.velocity(1.6), 3.0, 1e-12);
  EXPECT_NEAR(tr.position(1.0), 1.5, 1e-12);
  EXPECT_NEAR(tr.position(2.2), 6.0 - 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(tr.position(tr.duration()), 6.0);
}

TEST(Trajectory1D, TriangleBecomesTrapezoidContinuously) {
  // The speed limit is just reached over 1.5 m + 0.9 m = 2.4 m, in 1.6 s.
  EXPECT_NEAR(make1d(0, 0, 2.4).duration(), 1.6, 1e-12);
  EXPECT_NEAR(make1d(0, 0, 2.4 - 1e-9).duration(), triangle_time(2.4 - 1e-9), 1e-12);
  EXPECT_NEAR(make1d(0, 0, 2.4 - 1e-9).duration(), make1d(0, 0, 2.4 + 1e-9).duration(), 1e-8);
  EXPECT_LE(make1d(0, 0, 2.4 + 1e-6).velocity(1.0), 3.0);
}

TEST(Trajectory1D, MovingAwayIsBrakedFirst) {
  // 2 m/s away: brake 0.4 s (0.4 m further away), then rest-to-rest over 1.4 m.
  const auto tr = make1d(0, -2, 1);
  EXPECT_NEAR(tr.duration(), 0.4 + triangle_time(1.4), 1e-12);
  EXPECT_NEAR(tr.position(0.4), -0.4, 1e-12);
  EXPECT_NEAR(tr.velocity(0.4), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(tr.acceleration(0.2), 5.0);  // braking, not the weaker speeding-up limit
  EXPECT_DOUBLE_EQ(tr.position(tr.duration()), 1.0);
}

TEST(Trajectory1D, SpeedOverTheLimitIsBrakedToIt) {
  // 4 m/s towards a target 10 m away: brake 0.2 s to 3 m/s (0.7 m), cruise 8.4 m (2.8 s), then
  // brake 0.6 s.
  const auto tr = make1d(0, 4, 10);
  EXPECT_NEAR(tr.duration(), 0.2 + 2.8 + 0.6, 1e-12);
  EXPECT_NEAR(tr.velocity(0.1), 3.5, 1e-12);
  EXPECT_NEAR(tr.velocity(1.0), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(tr.position(tr.duration()), 10.0);
}

TEST(Trajectory1D, TooFastToStopOvershootsAndComesBack) {
  // 3 m/s towards a target 0.5 m away: it stops 0.9 m away after 0.6 s and comes back 0.4 m.
  const auto tr = make1d(0, 3, 0.5);
  EXPECT_NEAR(tr.duration(), 0.6 + triangle_time(0.4), 1e-12);
  EXPECT_NEAR(tr.position(0.6), 0.9, 1e-12);
  EXPECT_LT(tr.velocity(0.7), 0.0);
  EXPECT_DOUBLE_EQ(tr.position(tr.duration()), 0.5);
  // Mirrored: the same profile in the other direction.
  const auto m = make1d(0, -3, -0.5);
  EXPECT_NEAR(m.duration(), tr.duration(), 1e-12);
  EXPECT_NEAR(m.position(0.8), -tr.position(0.8), 1e-12);
}

TEST(Trajectory1D, AtRestOnTheTargetStays) {
  const auto tr = make1d(2, 0, 2);
  EXPECT_EQ(tr.duration(), 0.0);
  EXPECT_EQ(tr.position(1.0), 2.0);
  EXPECT_EQ(tr.velocity(1.0), 0.0);
}

TEST(Trajectory1D, RandomProfilesAreContinuousAndEndAtRest) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-6, 6), vel(-4, 4);
  for (int k = 0; k < 2000; ++k) {
    const double x0 = pos(rng), v0 = vel(rng), target = pos(rng);
    const auto tr = make1d(x0, v0, target);
    EXPECT_LE(tr.n, Trajectory1D<double>::kMaxPhases);
    EXPECT_NEAR(tr.x[0], x0, 1e-12);
    const double dt = 1e-3;
    for (double t = 0; t < tr.duration() + 0.01; t += dt) {
      ASSERT_NEAR(tr.position(t + dt), tr.position(t), 4.0 * dt + 1e-9) << k;
      ASSERT_NEAR(tr.velocity(t + dt), tr.velocity(t), 5.0 * dt + 1e-9) << k;
      ASSERT_LE(std::fabs(tr.velocity(t)), std::max(3.0, std::fabs(v0)) + 1e-9) << k;
    }
    // The last phase lands on the target at rest (no jump when position() switches to target).
    const int last = tr.n - 1;
    if (last >= 0) {
      const double u = tr.t_start[tr.n] - tr.t_start[last];
      EXPECT_NEAR(tr.x[last] + u * (tr.v[last] + 0.5 * tr.acc[last] * u), target, 1e-9) << k;
      EXPECT_NEAR(tr.v[last] + tr.acc[last] * u, 0.0, 1e-9) << k;
    }
  }
}

struct Scene {
  Vec2 p0, v0, target;
};

Scene random_scene(std::mt19937& rng, double max_speed = 3.5) {
  std::uniform_real_distribution<double> x(-6, 6), y(-4.5, 4.5), unit(0, 1);
  const double speed = max_speed * unit(rng), angle = 6.283185307179586 * unit(rng);
  return {{x(rng), y(rng)}, Vec2::polar(speed, angle), {x(rng), y(rng)}};
}

TEST(Trajectory2D, EndsAtRestOnTheTargetWithinTheLimits) {
  std::mt19937 rng(11);
  const double a = kRobot.max_accel, b = kRobot.max_brake;
  int synced = 0;
  for (int k = 0; k < 2000; ++k) {
    const Scene s = random_scene(rng);
    const auto tr = Trajectory2D<double>::make(kRobot, s.p0, s.v0, s.target);
    const double T = tr.duration();
    ASSERT_TRUE(std::isfinite(T)) << k;
    EXPECT_EQ(tr.position(T).x, s.target.x);
    EXPECT_EQ(tr.position(T).y, s.target.y);
    EXPECT_EQ(tr.velocity(T).norm(), 0.0);
    EXPECT_EQ(tr.position(0).x, s.p0.x);
    const double cap = std::max(kRobot.max_speed, s.v0.norm());
    // Both axes arrive together unless that split would take the speed over the cap.
    const bool together = std::fabs(tr.x.duration() - tr.y.duration()) < 1e-6;
    synced += together;
    if (!together) {
      EXPECT_GT(tr.peak_speed2(), cap * cap * (1 - 1e-3)) << k;
    }
    const double dt = 1e-3;
    for (double t = 0; t <= T; t += dt) {
      const Vec2 v = tr.velocity(t), acc = tr.acceleration(t);
      ASSERT_LE(v.norm(), cap * (1 + 1e-9)) << k << " t " << t;
      ASSERT_LE(acc.norm(), std::max(a, b) * (1 + 1e-9)) << k << " t " << t;
      // Speeding up (the part of the acceleration along the velocity) is bounded by max_accel.
      if (v.norm() > 1e-9) {
        ASSERT_LE(acc.dot(v) / v.norm(), a * (1 + 1e-9)) << k << " t " << t;
      }
      // Continuous position, consistent with the velocity.
      const Vec2 step = tr.position(t + dt) - tr.position(t);
      ASSERT_LE((step - v * dt).norm(), 0.5 * b * dt * dt + 1e-9) << k << " t " << t;
    }
  }
  EXPECT_GT(synced, 1800);  // the cap is the exception
}

TEST(Trajectory2D, FromRestBothAxesArriveTogether) {
  std::mt19937 rng(3);
  for (int k = 0; k < 1000; ++k) {
    Scene s = random_scene(rng);
    s.v0 = {};
    const auto tr = Trajectory2D<double>::make(kRobot, s.p0, s.v0, s.target);
    EXPECT_NEAR(tr.x.duration(), tr.y.duration(), 1e-6) << k;
    // From rest along a straight line: no faster than the 1-D profile over the distance.
    EXPECT_GE(tr.duration(), make1d(0, 0, (s.target - s.p0).norm()).duration() - 1e-9) << k;
  }
}

TEST(Trajectory2D, AlongOneAxisUsesTheFullLimits) {
  const auto tr = Trajectory2D<double>::make(kRobot, {1, 2}, {0, 0}, {7, 2});
  EXPECT_NEAR(tr.duration(), 2.8, 1e-12);
  EXPECT_EQ(tr.y.duration(), 0.0);
  EXPECT_EQ(tr.position(1.0).y, 2.0);
}

TEST(Trajectory2D, FullSpeedSidewaysStaysUnderTheLimit) {
  // Running at max_speed along y while the target lies along x: the shares must not let x speed
  // up while y still brakes slowly.
  const auto tr = Trajectory2D<double>::make(kRobot, {0, 0}, {0, 3}, {3, 0});
  EXPECT_LE(tr.peak_speed2(), 9.0 * (1 + 1e-9));
  EXPECT_LT(tr.duration(), 5.0);
  EXPECT_EQ(tr.position(tr.duration()).x, 3.0);
}

// The straight-line bound SBIP prunes with: reaction, then accelerate straight from |v0|.
double straight_line_bound(const RobotParams& r, Vec2 p0, Vec2 v0, Vec2 target) {
  const double d = (target - (p0 + v0 * r.reaction_time)).norm();
  const double s0 = v0.norm();
  if (s0 >= r.max_speed) return r.reaction_time + d / s0;
  return r.reaction_time + motion_detail::run_time(d, s0, motion_detail::LimitsT<double>(r));
}

TEST(TimeToReach, HandComputedCases) {
  const double tr = kRobot.reaction_time;
  // From rest: sqrt(2 d / a) while under the speed limit.
  EXPECT_NEAR(time_to_reach(kRobot, {0, 0}, {0, 0}, {1, 0}), tr + std::sqrt(2.0 / 3.0), 1e-12);
  // Cruising at max_speed straight at it.
  EXPECT_NEAR(time_to_reach(kRobot, {0, 0}, {3, 0}, {4.3, 0}), tr + 4.0 / 3.0, 1e-12);
  // Moving straight away at 2 m/s: drifts 0.2 m, brakes 0.4 s (0.4 m), then 1.2 m from rest.
  EXPECT_NEAR(time_to_reach(kRobot, {0, 0}, {-2, 0}, {0.6, 0}), tr + 0.4 + std::sqrt(0.8), 1e-12);
  // Sideways at 1 m/s, 1.2 m ahead: the along part (from rest) is the longer one.
  EXPECT_NEAR(time_to_reach(kRobot, {0, -0.1}, {0, 1}, {1.2, 0}), tr + std::sqrt(0.8), 1e-12);
  // Sideways at 3 m/s, 0.1 m ahead: braking (0.6 s) and coming back 0.9 m (3/sqrt(15) s) rules.
  EXPECT_NEAR(time_to_reach(kRobot, {0, -0.3}, {0, 3}, {0.1, 0}), tr + 0.6 + 3.0 / std::sqrt(15.0),
              1e-12);
  // On the point the robot drifts to during its reaction time.
  EXPECT_DOUBLE_EQ(time_to_reach(kRobot, {0, 0}, {1, 1}, {0.1, 0.1}), tr);
}

TEST(TimeToReach, NeverLaterThanStoppingThereAndNeverBelowTheStraightLineBound) {
  std::mt19937 rng(5);
  for (int k = 0; k < 10000; ++k) {
    const Scene s = random_scene(rng);
    const double reach = time_to_reach(kRobot, s.p0, s.v0, s.target);
    EXPECT_LE(reach, time_to_stop_at(kRobot, s.p0, s.v0, s.target) + 1e-9) << k;
    EXPECT_GE(reach, straight_line_bound(kRobot, s.p0, s.v0, s.target) - 1e-12) << k;
  }
}

// The control law behind time_to_reach, simulated in the field's frame with a small time step:
// keep the velocity during the reaction time; then along the line to the target brake any motion
// away, accelerate up to max_speed (braking anything above it), and across the line brake the
// sideways speed and accelerate back towards the line. Returns reaction + the later of the two
// events (passing the target's distance along the line; being back on the line).
double simulate_reach(const RobotParams& r, Vec2 p0, Vec2 v0, Vec2 target) {
  const double dt = 1e-4;
  const Vec2 p1 = p0 + v0 * r.reaction_time;
  const double dist = (target - p1).norm();
  if (dist == 0) return r.reaction_time;
  const Vec2 e = (target - p1) / dist, n{-e.y, e.x};
  Vec2 p = p1, v = v0;
  double t_along = -1, t_across = std::fabs(v.dot(n)) < 1e-12 ? 0.0 : -1.0;
  bool returning = false;
  for (double t = 0; t < 20 && (t_along < 0 || t_across < 0); t += dt) {
    const double ue = v.dot(e), un = v.dot(n), pn = (p - p1).dot(n);
    double ae;  // (1e-9: the frame's rounding must not count as motion to brake)
    if (ue < -1e-9) ae = std::min(r.max_brake, -ue / dt);
    else if (ue > r.max_speed + 1e-9) ae = -std::min(r.max_brake, (ue - r.max_speed) / dt);
    else ae = std::min(r.max_accel, (r.max_speed - ue) / dt);
    double an;
    if (!returning && std::fabs(un) > 0 && (pn * un >= 0)) {
      an = -std::copysign(std::min(r.max_brake, std::fabs(un) / dt), un);  // moving off the line
      if (std::fabs(un) <= r.max_brake * dt) returning = true;
    } else {
      returning = true;
      const double toward = -std::copysign(1.0, pn);  // speed up towards the line
      an = toward * std::min(r.max_accel, std::max(0.0, r.max_speed - toward * un) / dt);
    }
    const Vec2 acc = e * ae + n * an;
    const Vec2 p_next = p + v * dt + acc * (0.5 * dt * dt);
    const double se = (p - p1).dot(e), se_next = (p_next - p1).dot(e);
    const double pn_next = (p_next - p1).dot(n);
    if (t_along < 0 && se_next >= dist) t_along = t + dt * (dist - se) / (se_next - se);
    if (t_across < 0 && returning && pn != 0 && pn * pn_next <= 0)
      t_across = t + dt * pn / (pn - pn_next);
    p = p_next;
    v += acc * dt;
  }
  return r.reaction_time + std::max(t_along, t_across);
}

TEST(TimeToReach, MatchesASimulationOfItsControlLaw) {
  std::mt19937 rng(13);
  double worst = 0;
  for (int k = 0; k < 10000; ++k) {
    const Scene s = random_scene(rng);
    const double closed = time_to_reach(kRobot, s.p0, s.v0, s.target);
    const double sim = simulate_reach(kRobot, s.p0, s.v0, s.target);
    EXPECT_NEAR(closed, sim, 1e-3) << k;
    worst = std::max(worst, std::fabs(closed - sim));
  }
  RecordProperty("worst_difference_s", std::to_string(worst));
}

// Documented slope bound at distance D from the drift point p1.
double slope_bound(const RobotParams& r, double speed, double D) {
  const double a = r.max_accel, b = r.max_brake, vm = r.max_speed;
  const double K = std::max({1 / a, 1 / b + 1 / std::sqrt(a * b), (1 + speed / vm) / b});
  return std::max(1 / vm, 1 / std::sqrt(2 * a * D)) + K * speed / D;
}

// Robot classes with the braking limit above, below and equal to the speeding-up one.
RobotParams robot_class(int i) {
  RobotParams r;  // 3 m/s, 3 and 5 m/s^2
  if (i == 1) r = {0.09, 0.15, 2.0, 4.5, 3.0, 0.1, 0.0};
  if (i == 2) r = {0.09, 0.15, 4.0, 2.0, 2.0, 0.0, 0.0};
  return r;
}

TEST(TimeToReach, ContinuousAlongRays) {
  // No jump between neighbouring points of a ray beyond what the documented slope bound allows
  // (SBIP prunes with that bound); half the rays pass close by p1, a ray through p1 is the
  // documented exception.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0, 1);
  const double ds = 1e-3;
  double tightest = 0;  // the largest jump seen, as a fraction of what the bound allows
  for (int k = 0; k < 3000; ++k) {
    const RobotParams r = robot_class(k % 3);
    const Scene s = random_scene(rng, 1.2 * r.max_speed);
    const Vec2 p1 = s.p0 + s.v0 * r.reaction_time;
    const Vec2 dir = Vec2::polar(1, 6.283185307179586 * unit(rng));
    const Vec2 beside = Vec2{-dir.y, dir.x} * (0.1 * unit(rng));  // passes p1 this close
    const Vec2 origin = k % 2 == 0 ? s.target : p1 - dir * (4 * unit(rng)) + beside;
    double prev = time_to_reach(r, s.p0, s.v0, origin);
    for (double sv = ds; sv <= 8; sv += ds) {
      const Vec2 q0 = origin + dir * (sv - ds), q1 = origin + dir * sv;
      const double t = time_to_reach(r, s.p0, s.v0, q1);
      const double D = distance_to_segment(p1, q0, q1);
      if (D < 1e-3) {  // passing within a millimetre of p1
        prev = t;
        continue;
      }
      const double allowed = slope_bound(r, s.v0.norm(), D) * ds;
      ASSERT_LE(std::fabs(t - prev), allowed * (1 + 1e-6) + 1e-12) << k << " s " << sv;
      tightest = std::max(tightest, std::fabs(t - prev) / allowed);
      prev = t;
    }
  }
  RecordProperty("tightest_fraction_of_bound", std::to_string(tightest));
}

TEST(TimeToReach, NonDecreasingAlongRaysFromTheDriftPoint) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 1000; ++k) {
    const Scene s = random_scene(rng);
    const Vec2 p1 = s.p0 + s.v0 * kRobot.reaction_time;
    const Vec2 dir = Vec2::polar(1, 6.283185307179586 * unit(rng));
    double prev = kRobot.reaction_time;
    for (double sv = 1e-3; sv <= 8; sv += 1e-2) {
      const double t = time_to_reach(kRobot, s.p0, s.v0, p1 + dir * sv);
      ASSERT_GE(t, prev - 1e-12) << k << " s " << sv;
      prev = t;
    }
  }
}

TEST(TimeToReach, FloatAgreesWithDouble) {
  std::mt19937 rng(23);
  const RobotParamsF rf = kRobot.as<float>();
  auto f = [](Vec2 v) { return Vec2f{static_cast<float>(v.x), static_cast<float>(v.y)}; };
  for (int k = 0; k < 10000; ++k) {
    const Scene s = random_scene(rng);
    EXPECT_NEAR(time_to_reach(rf, f(s.p0), f(s.v0), f(s.target)),
                time_to_reach(kRobot, s.p0, s.v0, s.target), 1e-3)
        << k;
    if (k % 10 == 0) {
      EXPECT_NEAR(time_to_stop_at(rf, f(s.p0), f(s.v0), f(s.target)),
                  time_to_stop_at(kRobot, s.p0, s.v0, s.target), 1e-3)
          << k;
    }
  }
}

TEST(TimeToStopAt, IsTheReactionPlusTheTrajectory) {
  const double t = time_to_stop_at(kRobot, {0, 0}, {0, 0}, {6, 0});
  EXPECT_NEAR(t, kRobot.reaction_time + 2.8, 1e-12);
  // Moving during the reaction time: the trajectory starts from the drifted point.
  const double moving = time_to_stop_at(kRobot, {-0.2, 0}, {2, 0}, {6, 0});
  const auto tr = Trajectory2D<double>::make(kRobot, {0, 0}, {2, 0}, {6, 0});
  EXPECT_NEAR(moving, kRobot.reaction_time + tr.duration(), 1e-12);
}

}  // namespace
}  // namespace tiki::model
