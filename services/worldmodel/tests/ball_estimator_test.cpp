// The ball's decelerations estimated from noisy detections on carpets that are not the nominal
// one: rolling, sliding then rolling, before enough evidence, balls that jump, balls that stop, a
// roll the caller took for a slide.
#include "tiki/worldmodel/ball_estimator.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "tiki/model/ball_flat.hpp"

using namespace tiki;
using model::BallParams;
using model::FlatBall;
using model::Vec2;
using worldmodel::BallEstimator;

namespace {

constexpr double kDt = 1.0 / 60;
const BallParams kNominal{};

BallParams carpet(double acc_slide, double acc_roll) {
  BallParams b;
  b.acc_slide = acc_slide;
  b.acc_roll = acc_roll;
  return b;
}

// The vision at 60 Hz with 2 mm of noise per coordinate; some frames are seen by a second camera
// too, and some detections arrive after the next one.
struct Vision {
  std::mt19937 rng;
  std::normal_distribution<double> noise{0.0, 0.002};
  std::uniform_real_distribution<double> u{0.0, 1.0};
  double t = 0;
  std::uint64_t segment = 0;

  explicit Vision(unsigned seed) : rng(seed) {}

  // A ball at origin in a random direction: kicked (it slides first) or rolling.
  FlatBall ball(const BallParams& b, double v_min, double v_max, bool kicked, Vec2 origin) {
    const double speed = v_min + (v_max - v_min) * u(rng);
    const double angle = 2 * std::numbers::pi * u(rng);
    return kicked ? FlatBall::kick(b, origin, speed, angle)
                  : FlatBall::from_state(b, origin, Vec2::polar(speed, angle), 2 * speed);  // rolls
  }
  // ... somewhere on the field.
  FlatBall ball(const BallParams& b, double v_min, double v_max, bool kicked) {
    return ball(b, v_min, v_max, kicked, {8 * u(rng) - 4, 6 * u(rng) - 3});
  }

  // Feeds `ball` for `duration` s (lying still after its stop), in the current segment; said to
  // slide where it does, or all along when the caller's filter is wrong about it.
  void watch(BallEstimator& est, const FlatBall& ball, double duration, bool said_sliding = false) {
    struct Seen {
      double t;
      Vec2 pos;
      bool sliding;
    };
    std::vector<Seen> seen;
    for (double s = 0; s < duration; s += kDt) {
      const int cameras = u(rng) < 0.3 ? 2 : 1;
      for (int c = 0; c < cameras; ++c) {
        const Vec2 p = ball.position(s);
        seen.push_back({t + s, {p.x + noise(rng), p.y + noise(rng)}, said_sliding || ball.sliding_at(s)});
      }
    }
    for (std::size_t i = 1; i < seen.size(); ++i)
      if (u(rng) < 0.1) std::swap(seen[i - 1], seen[i]);
    for (const Seen& d : seen) est.add(d.t, d.pos, segment, d.sliding);
    t += duration;
  }
  // The ball was disturbed: a new segment, a while later.
  void disturb(double pause = 1.0) {
    ++segment;
    t += pause;
  }
  // `balls` random balls one after another, each fed until `after_stop` s past its stop.
  void watch_balls(BallEstimator& est, const BallParams& truth, int balls, double v_min, double v_max, bool kicked,
                   double after_stop = 0, bool said_sliding = false) {
    for (int i = 0; i < balls; ++i) {
      const FlatBall b = ball(truth, v_min, v_max, kicked);
      watch(est, b, b.t_stop + after_stop, said_sliding);
      disturb();
    }
  }
};

void report(const char* test, const BallEstimator& est) {
  const BallParams e = est.estimate();
  std::printf("%s: acc_roll %.4f (%d fits), acc_slide %.4f (%d fits)\n", test, e.acc_roll,
              est.roll_fits(), e.acc_slide, est.slide_fits());
}

}  // namespace

TEST(BallEstimator, RollingOnSlowerCarpet) {
  const BallParams truth = carpet(kNominal.acc_slide, 0.45);
  BallEstimator est(kNominal);
  Vision vision(1);
  vision.watch_balls(est, truth, 6, 1.5, 3.0, false);
  report("RollingOnSlowerCarpet", est);
  EXPECT_NEAR(est.estimate().acc_roll, 0.45, 0.045);
  EXPECT_EQ(est.estimate().acc_slide, kNominal.acc_slide);
  EXPECT_EQ(est.slide_fits(), 0);
}

TEST(BallEstimator, SlidingThenRolling) {
  const BallParams truth = carpet(3.6, 0.4);
  BallEstimator est(kNominal);
  Vision vision(2);
  vision.watch_balls(est, truth, 10, 4.0, 6.0, true);
  report("SlidingThenRolling", est);
  EXPECT_GE(est.slide_fits(), 5);
  EXPECT_NEAR(est.estimate().acc_slide, 3.6, 0.36);
  EXPECT_NEAR(est.estimate().acc_roll, 0.4, 0.04);
}

TEST(BallEstimator, NominalUntilEnoughEvidence) {
  const BallParams truth = carpet(3.6, 0.45);
  BallEstimator est(kNominal);
  Vision vision(3);
  EXPECT_EQ(est.estimate().acc_roll, kNominal.acc_roll);
  EXPECT_EQ(est.estimate().acc_slide, kNominal.acc_slide);
  // Short rolls, about two windows each, so that the evidence grows a little at a time.
  while (est.roll_fits() < 5) {
    EXPECT_EQ(est.estimate().acc_roll, kNominal.acc_roll) << est.roll_fits() << " fits";
    vision.watch(est, vision.ball(truth, 1.5, 3.0, false), 1.3);
    vision.disturb();
  }
  report("NominalUntilEnoughEvidence", est);
  EXPECT_NEAR(est.estimate().acc_roll, 0.45, 0.045);
  EXPECT_EQ(est.estimate().acc_slide, kNominal.acc_slide);
}

// Every second the rolling ball jumps 0.2-0.5 m and goes on in another direction, with no pause:
// about every other window spans a jump unless the segments keep them apart.
void jumping_balls(bool segment_changes, const char* test) {
  const BallParams truth = carpet(kNominal.acc_slide, 0.45);
  BallEstimator est(kNominal);
  Vision vision(segment_changes ? 4 : 5);
  FlatBall b = vision.ball(truth, 1.5, 3.0, false);
  for (int i = 0; i < 30; ++i) {
    constexpr double kPiece = 1.0;  // s between jumps
    vision.watch(est, b, kPiece);
    if (segment_changes) vision.disturb(0);
    const double length = 0.2 + 0.3 * vision.u(vision.rng);
    const Vec2 jump = Vec2::polar(length, 2 * std::numbers::pi * vision.u(vision.rng));
    b = vision.ball(truth, 1.5, 3.0, false, b.position(kPiece) + jump);
  }
  report(test, est);
  EXPECT_NEAR(est.estimate().acc_roll, 0.45, 0.045);
}

TEST(BallEstimator, JumpWithSegmentChange) { jumping_balls(true, "JumpWithSegmentChange"); }

// The caller missed the disturbance: the window across the jump does not fit a free ball.
TEST(BallEstimator, JumpWithinSegment) { jumping_balls(false, "JumpWithinSegment"); }

TEST(BallEstimator, StopInsideWindow) {
  const BallParams truth = carpet(kNominal.acc_slide, 0.45);
  BallEstimator est(kNominal);
  Vision vision(6);
  vision.watch_balls(est, truth, 12, 0.6, 1.5, false, 2.0);  // slow balls: most windows see the stop
  report("StopInsideWindow", est);
  EXPECT_NEAR(est.estimate().acc_roll, 0.45, 0.045);
}

// A ball deflected off a robot may roll where the caller's filter expects a slide: the fits say
// what phase it is in, not the flag.
TEST(BallEstimator, ARollSaidToSlideCountsAsRolling) {
  const BallParams truth = carpet(kNominal.acc_slide, 0.45);
  BallEstimator est(kNominal);
  Vision vision(7);
  vision.watch_balls(est, truth, 8, 1.5, 3.0, false, 0, true);
  report("ARollSaidToSlideCountsAsRolling", est);
  EXPECT_EQ(est.slide_fits(), 0);
  EXPECT_EQ(est.estimate().acc_slide, kNominal.acc_slide);
  EXPECT_NEAR(est.estimate().acc_roll, 0.45, 0.045);
}
