// The filters as a team relies on them: our commands predict our robots, late camera frames are
// fused where they belong, several hypotheses per id are resolved by likelihood, the ball's flight
// is dropped when the ball is caught in the air and hands over to the ground when it lands, and the
// ball's decelerations are measured when the vision sends none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "tiki/common/seq.hpp"
#include "tiki/model/ball_chip.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/worldmodel/world_builder.hpp"
#include "vision_frame.hpp"

using namespace tiki;
using test::Frame;
using worldmodel::Vec2;

namespace {

constexpr double kDt = 1.0 / 60;

struct Noise {
  std::mt19937 rng{42};
  std::normal_distribution<double> n{0.0, 0.002};
  double operator()() { return n(rng); }
};

tiki_msg_RobotCommand command(int id, double forward, double t) {
  tiki_msg_RobotCommand c{};
  c.robot_id = static_cast<std::uint8_t>(id);
  c.vel_forward = forward;
  c.t_issued = t;
  return c;
}

// Our robot 2 (blue) facing +x: still for a second, then told 2 m/s forward; it speeds up as our
// class of robot does (3 m/s^2). Returns the velocity error RMS over the speeding up and, at the
// end, the state predicted 50 ms past the last frame.
struct SpeedUp {
  double vel_rms;
  tiki_msg_RobotState ahead;
};
SpeedUp speed_up(bool commands_known) {
  worldmodel::WorldBuilder w({});
  Noise noise;
  double x = 0, v = 0, err2 = 0;
  int n = 0;
  tiki_msg_RobotState last{};
  for (int k = 0; k < 120; ++k) {
    const double t = k * kDt;
    const double set = t >= 1.0 ? 2.0 : 0.0;
    if (commands_known) w.set_command(command(2, set, t));
    const double v1 = std::min(set, v + 3.0 * kDt);
    x += 0.5 * (v + v1) * kDt;
    v = v1;
    Frame f(0, t + kDt);
    f.robot(true, 2, x + noise(), noise(), 0);
    w.add_frame(*f);
    last = view(w.build(t + kDt)->ours)[0];
    if (t >= 1.0) {
      err2 += std::pow(last.vel.x - v, 2);
      ++n;
    }
  }
  return {std::sqrt(err2 / n), view(w.build(120 * kDt + 0.05)->ours)[0]};
}

}  // namespace

TEST(Tracking, OurCommandsPredictOurRobot) {
  const SpeedUp with = speed_up(true), without = speed_up(false);
  std::printf("velocity RMS while speeding up: %.3f m/s with our commands, %.3f without\n", with.vel_rms,
              without.vel_rms);
  EXPECT_LT(with.vel_rms, 0.08);
  EXPECT_LT(with.vel_rms, 0.6 * without.vel_rms);
  // Still speeding up 50 ms on, as the command says (not at the speed of the last frame).
  const double v_end = std::min(2.0, 3.0 * (120 * kDt + 0.05 - 1.0));
  EXPECT_NEAR(with.ahead.vel.x, v_end, 0.1);
}

TEST(Tracking, LateFramesAreFusedByCaptureTime) {
  // A robot at 1 m/s seen by two cameras; camera 1's frames arrive two frames late.
  auto run = [](bool late) {
    worldmodel::WorldBuilder w({});
    Noise noise;
    double err2 = 0;
    int n = 0;
    for (int k = 0; k < 180; ++k) {
      const double t = k * kDt;
      auto seen = [&](double tc) { return Vec2{-1.0 + 1.0 * tc + noise(), noise()}; };
      Frame a(0, t);
      const Vec2 pa = seen(t);
      a.robot(false, 5, pa.x, pa.y, 0);
      w.add_frame(*a);
      const double tb = late ? t - 2 * kDt : t;
      Frame b(1, tb);
      const Vec2 pb = seen(tb);
      b.robot(false, 5, pb.x, pb.y, 0);
      w.add_frame(*b);
      const auto s = w.build(t);
      if (k < 60) continue;
      const auto& r = view(s->theirs)[0];
      err2 += std::pow(r.pos.x - (-1.0 + t), 2) + std::pow(r.vel.x - 1.0, 2);
      ++n;
    }
    return std::sqrt(err2 / n);
  };
  const double in_order = run(false), late = run(true);
  std::printf("error (position and velocity) %.4f in order, %.4f with late frames\n", in_order, late);
  EXPECT_LT(late, 1.3 * in_order);
  EXPECT_LT(late, 0.05);
}

TEST(Tracking, FramesOlderThanTheLateWindowAreDropped) {
  worldmodel::WorldBuilder w({});
  for (int k = 0; k < 30; ++k) {
    Frame f(0, k * kDt);
    f.robot(true, 1, 0, 0, 0);
    w.add_frame(*f);
  }
  Frame old(1, 29 * kDt - 0.3);  // 0.3 s older than the newest: stale
  old.robot(true, 1, 2, 2, 0);
  w.add_frame(*old);
  EXPECT_EQ(w.late_dropped(), 1u);
  EXPECT_NEAR(view(w.build(29 * kDt)->ours)[0].pos.x, 0.0, 0.01);
}

TEST(Tracking, AFlickeringDetectionElsewhereDoesNotTakeOver) {
  // Robot 4 at (1, 1) every frame; every third frame the vision also reports id 4 at (3, -2) (a
  // second robot wearing the same pattern, a reflection): two hypotheses, the likelier published.
  worldmodel::WorldBuilder w({});
  double worst = 0;
  for (int k = 0; k < 120; ++k) {
    const double t = k * kDt;
    Frame f(0, t);
    f.robot(true, 4, 1, 1, 0);
    if (k % 3 == 0 && k > 30) f.robot(true, 4, 3, -2, 0);
    w.add_frame(*f);
    if (k > 30) worst = std::max(worst, std::abs(view(w.build(t)->ours)[0].pos.x - 1.0));
  }
  EXPECT_LT(worst, 0.01);
}

TEST(Tracking, ARobotPutBackElsewhereIsFollowedAtOnce) {
  // Taken off for 0.3 s (less than the time a lost robot is kept), put back 2 m away.
  worldmodel::WorldBuilder w({});
  double t = 0;
  for (; t < 1.0; t += kDt) {
    Frame f(0, t);
    f.robot(true, 6, -1, 0, 0);
    w.add_frame(*f);
  }
  t += 0.3;
  int frames = 0;
  for (; frames < 10; ++frames, t += kDt) {
    Frame f(0, t);
    f.robot(true, 6, 1, 0, 0);
    w.add_frame(*f);
    if (std::abs(view(w.build(t)->ours)[0].pos.x - 1.0) < 0.01) break;
  }
  EXPECT_LE(frames, 1);
}

namespace {

// A chip by robot 5 behind the ball at the origin towards +x, 4 m/s at 45 degrees (0.58 s in the
// air, up to 0.41 m), seen by one calibrated camera at (1.5, 1) 4 m up; detections put a ball in
// the air on the ground plane along the camera's ray.
struct Chip {
  worldmodel::WorldBuilder w{{}};
  Noise noise;
  double t = 0, t_kick = 0;
  const Vec2 camera{1.5, 1.0};
  const model::BallParams ball{};
  const model::ChipBall chip = model::ChipBall::kick(ball, {0, 0}, 4.0, std::numbers::pi / 4, 0.0);
  Chip() {
    w.set_geometry(*test::camera_geometry(camera.x, camera.y, 4.0, true));
    for (; t < 0.5; t += kDt) see({0, 0}, 0);
    t_kick = t - kDt / 2;
  }
  tiki_msg_BallState see(Vec2 p, double z) {
    Frame f(0, t);
    f.robot(true, 5, -0.12, 0, 0);
    const Vec2 seen = camera + (p - camera) * (4.0 / (4.0 - z));
    f.ball(seen.x + noise(), seen.y + noise());
    w.add_frame(*f);
    return w.build(t)->ball;
  }
  tiki_msg_BallState fly_until(double tau_end) {
    tiki_msg_BallState b{};
    for (; t - t_kick < tau_end; t += kDt) b = see(chip.position(t - t_kick), chip.height(t - t_kick));
    return b;
  }
};

}  // namespace

TEST(Tracking, AChipLandsAndRollsOnTheGround) {
  Chip s;
  tiki_msg_BallState b = s.fly_until(0.3);
  ASSERT_EQ(s.w.kicks(), 1u);
  ASSERT_EQ(s.w.chips(), 1u);
  EXPECT_GT(b.z, 0.2);
  b = s.fly_until(s.chip.t_roll + 0.3);  // every hop done, rolling
  const double tau = s.t - kDt - s.t_kick;
  EXPECT_EQ(b.z, 0.0);
  EXPECT_NEAR(b.pos.x, s.chip.position(tau).x, 0.05);
  EXPECT_NEAR(std::hypot(b.vel.x, b.vel.y), s.chip.velocity(tau).norm(), 0.15);
  EXPECT_EQ(s.w.kicks(), 1u);  // the landings are no kicks
}

TEST(Tracking, AChipCaughtInTheAirIsNoLongerFlying) {
  Chip s;
  s.fly_until(0.25);
  ASSERT_EQ(s.w.chips(), 1u);
  // Stopped in the air by a robot's body: from now on the ball lies where it fell, 0.55 m out.
  tiki_msg_BallState b{};
  int frames = 0;
  for (; frames < 30; ++frames, s.t += kDt) {
    b = s.see({0.55, 0}, 0);
    if (b.z == 0 && std::abs(b.pos.x - 0.55) < 0.02) break;
  }
  std::printf("the ground took over %d frames after the catch\n", frames);
  EXPECT_LE(frames, 8);
}

TEST(Tracking, TheBallsDecelerationsAreMeasuredWithoutABallModel) {
  // A carpet slower than the nominal ball (0.3 m/s^2): balls rolling freely at 0.45 m/s^2.
  auto roll = [](bool model_sent) {
    worldmodel::WorldBuilder w({});
    if (model_sent) {
      dds::Sample<tiki_msg_FieldGeometry> g(&tiki_msg_FieldGeometry_desc);
      g->ball_models.has_straight_two_phase = true;
      g->ball_models.acc_slide = -2.5;
      g->ball_models.acc_roll = -0.25;
      g->ball_models.k_switch = 0.6;
      w.set_geometry(*g);
    }
    model::BallParams carpet;
    carpet.acc_roll = 0.45;
    Noise noise;
    double t = 0;
    for (int ball = 0; ball < 12; ++ball) {
      const double a = 0.5 * ball;
      const Vec2 from = Vec2::polar(2.0, a + std::numbers::pi);
      const auto m = model::FlatBall::from_state(carpet, from, Vec2::polar(2.5, a), 1e9);
      for (double tau = 0; tau < 4.0; tau += kDt, t += kDt) {
        const Vec2 p = m.position(tau);
        Frame f(0, t);
        f.ball(p.x + noise(), p.y + noise());
        w.add_frame(*f);
      }
      t += 1.0;  // the next ball is placed elsewhere a second later
    }
    return w.ball_params();
  };
  const auto measured = roll(false);
  std::printf("rolling deceleration measured: %.3f m/s^2\n", measured.acc_roll);
  EXPECT_NEAR(measured.acc_roll, 0.45, 0.045);
  EXPECT_EQ(measured.acc_slide, model::BallParams{}.acc_slide);  // never seen sliding
  const auto told = roll(true);  // the vision's model wins
  EXPECT_EQ(told.acc_roll, 0.25);
  EXPECT_EQ(told.acc_slide, 2.5);
}
