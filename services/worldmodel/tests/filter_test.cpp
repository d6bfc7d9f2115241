// The filters on scripted motions with vision noise: constant velocity, a ball rolling to a stop, a
// kick, a robot turning through +-pi, a camera hand-over, an outlier, an id swap, ball candidates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tiki/common/seq.hpp"
#include "tiki/model/ball_chip.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/worldmodel/world_builder.hpp"
#include "vision_frame.hpp"

using namespace tiki;
using worldmodel::Vec2;

namespace {

constexpr double kDt = 1.0 / 60;
const model::BallParams kBall{};

struct Noise {
  std::mt19937 rng{42};
  std::normal_distribution<double> n{0.0, 0.002};
  double operator()() { return n(rng); }
};

dds::Sample<tiki_msg_VisionFrame> frame(std::uint32_t cam, double t) {
  dds::Sample<tiki_msg_VisionFrame> f(&tiki_msg_VisionFrame_desc);
  f->camera_id = cam;
  f->t_capture = t;
  return f;
}
void add_robot(dds::Sample<tiki_msg_VisionFrame>& f, int id, Vec2 p, double o) {
  tiki_msg_VisionRobot r{};
  r.id = static_cast<std::uint8_t>(id);
  r.pos = {p.x, p.y};
  r.orientation = o;
  r.confidence = 1;
  push(f->robots_blue, r);
}
void add_ball(dds::Sample<tiki_msg_VisionFrame>& f, Vec2 p, double conf = 0.9) {
  tiki_msg_VisionBall b{};
  b.pos = {p.x, p.y};
  b.confidence = conf;
  push(f->balls, b);
}

}  // namespace

TEST(RobotFilter, ConstantVelocityThroughNoise) {
  worldmodel::WorldBuilder w({});
  Noise noise;
  double err2 = 0, verr2 = 0;
  int n = 0;
  for (int k = 0; k < 240; ++k) {
    const double t = k * kDt;
    const Vec2 truth{-2.0 + 1.5 * t, 0.5 - 0.8 * t};
    auto f = frame(0, t);
    add_robot(f, 1, {truth.x + noise(), truth.y + noise()}, 0.3);
    w.add_frame(*f);
    const auto s = w.build(t);
    if (k < 60) continue;  // converged after a second
    const auto& r = view(s->ours)[0];
    err2 += std::pow(r.pos.x - truth.x, 2) + std::pow(r.pos.y - truth.y, 2);
    verr2 += std::pow(r.vel.x - 1.5, 2) + std::pow(r.vel.y + 0.8, 2);
    ++n;
  }
  EXPECT_LT(std::sqrt(err2 / n), 0.003);   // about the raw 2 mm noise: the filter stays responsive
  EXPECT_LT(std::sqrt(verr2 / n), 0.08);
}

TEST(RobotFilter, TurnsThroughPiAndPredictsToNow) {
  worldmodel::WorldBuilder w({});
  for (int k = 0; k < 120; ++k) {
    const double t = k * kDt;
    auto f = frame(0, t);
    add_robot(f, 1, {0, 0}, std::remainder(2.5 + 3.0 * t, 2 * std::numbers::pi));  // crosses +-pi
    w.add_frame(*f);
  }
  const double t_last = 119 * kDt;
  const auto s = w.build(t_last + 0.05);  // 50 ms of latency predicted away
  const auto& r = view(s->ours)[0];
  EXPECT_NEAR(r.angular_vel, 3.0, 0.1);
  EXPECT_NEAR(std::remainder(r.orientation - (2.5 + 3.0 * (t_last + 0.05)), 2 * std::numbers::pi), 0.0,
              0.02);
  EXPECT_NEAR(s->t_state, t_last + 0.05, 1e-9);
}

TEST(RobotFilter, CameraHandOverKeepsTheTrackSmooth) {
  worldmodel::WorldBuilder w({});
  Noise noise;
  double worst_vel = 0;
  for (int k = 0; k < 180; ++k) {
    const double t = k * kDt;
    const double x = -1.5 + 1.0 * t;  // crosses x = 0 where the cameras' views overlap
    // Camera 0 sees x < 0.15, camera 1 x > -0.15; each has a small offset of its own.
    if (x < 0.15) {
      auto f = frame(0, t);
      add_robot(f, 3, {x + noise() + 0.002, noise()}, 0);
      w.add_frame(*f);
    }
    if (x > -0.15) {
      auto f = frame(1, t + 0.004);
      add_robot(f, 3, {x + 0.004 + noise() - 0.002, noise()}, 0);
      w.add_frame(*f);
    }
    if (k > 60) worst_vel = std::max(worst_vel, std::abs(view(w.build(t + 0.004)->ours)[0].vel.x - 1.0));
  }
  EXPECT_LT(worst_vel, 0.25);
}

TEST(RobotFilter, OutlierRejectedIdSwapAccepted) {
  worldmodel::WorldBuilder w({});
  double t = 0;
  for (; t < 1.0; t += kDt) {
    auto f = frame(0, t);
    add_robot(f, 4, {1, 1}, 0);
    w.add_frame(*f);
  }
  {
    auto f = frame(0, t);
    add_robot(f, 4, {3, -2}, 0);  // one wild detection
    w.add_frame(*f);
    EXPECT_NEAR(view(w.build(t)->ours)[0].pos.x, 1.0, 0.01);
  }
  // The id now belongs to a robot elsewhere: after a few frames the track follows it.
  for (int k = 0; k < 6; ++k) {
    t += kDt;
    auto f = frame(0, t);
    add_robot(f, 4, {3, -2}, 0);
    w.add_frame(*f);
  }
  EXPECT_NEAR(view(w.build(t)->ours)[0].pos.x, 3.0, 0.01);
}

TEST(BallFilter, RollsToAStopAsTheModelSays) {
  worldmodel::Settings st;
  worldmodel::WorldBuilder w(st);
  Noise noise;
  const auto truth = model::FlatBall::from_state(kBall, {-3, 0}, {2.0, 0.5}, 2.1);  // rolling
  double err2 = 0, verr2 = 0;
  int n = 0;
  for (int k = 0; k < 600; ++k) {
    const double t = k * kDt;
    auto f = frame(0, t);
    const Vec2 p = truth.position(t);
    add_ball(f, {p.x + noise(), p.y + noise()});
    w.add_frame(*f);
    const auto s = w.build(t);
    if (k < 30) continue;
    err2 += std::pow(s->ball.pos.x - p.x, 2) + std::pow(s->ball.pos.y - p.y, 2);
    const Vec2 v = truth.velocity(t);
    verr2 += std::pow(s->ball.vel.x - v.x, 2) + std::pow(s->ball.vel.y - v.y, 2);
    ++n;
  }
  EXPECT_LT(std::sqrt(err2 / n), 0.003);
  EXPECT_LT(std::sqrt(verr2 / n), 0.05);
}

TEST(BallFilter, KickDetectedWithinThreeFramesWithTheKicker) {
  worldmodel::WorldBuilder w({});
  Noise noise;
  double t = 0;
  // Robot 5 stands behind the ball.
  for (; t < 0.5; t += kDt) {
    auto f = frame(0, t);
    add_robot(f, 5, {-0.12, 0}, 0);
    add_ball(f, {noise(), noise()});
    w.add_frame(*f);
    w.build(t);
  }
  ASSERT_EQ(w.kicks(), 0u);
  const double t_kick = t - kDt / 2;
  const auto kick = model::FlatBall::kick(kBall, {0, 0}, 5.0, 0.2);
  int frames = 0;
  tiki_msg_BallState ball{};
  while (w.kicks() == 0 && frames < 10) {
    auto f = frame(0, t);
    add_robot(f, 5, {-0.12, 0}, 0);
    const Vec2 p = kick.position(t - t_kick);
    add_ball(f, {p.x + noise(), p.y + noise()});
    w.add_frame(*f);
    ball = w.build(t)->ball;
    t += kDt;
    ++frames;
  }
  EXPECT_LE(frames, 3);
  EXPECT_EQ(ball.last_touched_by, 5);
  // A few frames later the speed is right, within the sliding phase.
  for (int k = 0; k < 6; ++k, t += kDt) {
    auto f = frame(0, t);
    const Vec2 p = kick.position(t - t_kick);
    add_ball(f, {p.x + noise(), p.y + noise()});
    w.add_frame(*f);
    ball = w.build(t)->ball;
  }
  EXPECT_NEAR(std::hypot(ball.vel.x, ball.vel.y), kick.speed(t - kDt - t_kick), 0.3);
}

TEST(BallFilter, PicksTheCandidateItTracksAndHoldsABallInTheDribbler) {
  worldmodel::WorldBuilder w({});
  double t = 0;
  for (; t < 0.5; t += kDt) {
    auto f = frame(0, t);
    add_ball(f, {1, 1});
    add_robot(f, 2, {2, 2}, 0);
    w.add_frame(*f);
  }
  {
    auto f = frame(0, t);
    add_ball(f, {-3, 0}, 1.0);  // a brighter reflection elsewhere
    add_ball(f, {1.001, 1.0}, 0.5);
    w.add_frame(*f);
    EXPECT_NEAR(w.build(t)->ball.pos.x, 1.0, 0.01);
  }
  // The ball disappears while robot 2 reports it in its dribbler: held at the robot's bar (the
  // robot spec's center_to_dribbler, inside the hull's front).
  tiki_msg_RobotFeedback fb{};
  fb.robot_id = 2;
  fb.ball_in_dribbler = true;
  w.set_feedback(fb);
  for (int k = 0; k < 10; ++k) {
    t += kDt;
    auto f = frame(0, t);
    add_robot(f, 2, {2, 2}, 0);
    w.add_frame(*f);
  }
  const auto s = w.build(t);
  EXPECT_NEAR(s->ball.pos.x, 2.0 + model::RobotParams{}.ball_at_dribbler(0.0215), 0.005);
  EXPECT_NEAR(s->ball.pos.y, 2.0, 0.01);
  EXPECT_TRUE(view(s->ours)[0].has_ball);
}

// A robot of ours has the ball when the cameras see it at its bar, moving with it, whether or not
// its radio says so (a real robot's sensor may not; a simulator may not answer): not when the ball
// lies a few centimetres ahead, nor beside the bar.
TEST(BallFilter, ARobotHasTheBallTheCamerasSeeAtItsBar) {
  const double at_bar = model::RobotParams{}.ball_at_dribbler(0.0215);
  for (const auto& [ball, has] : {std::pair{Vec2{at_bar, 0.0}, true}, std::pair{Vec2{at_bar, 0.02}, true},
                                  std::pair{Vec2{at_bar + 0.04, 0.0}, false},
                                  std::pair{Vec2{at_bar, 0.05}, false}}) {
    worldmodel::WorldBuilder w({});
    double t = 0;
    for (; t < 0.5; t += kDt) {
      const Vec2 robot{-1.0 + 0.5 * t, 1.0};  // driving ahead at 0.5 m/s with the ball
      auto f = frame(0, t);
      add_robot(f, 3, robot, 0.0);
      add_ball(f, robot + ball);
      w.add_frame(*f);
      w.build(t);
    }
    const auto s = w.build(t - kDt);
    ASSERT_EQ(view(s->ours).size(), 1u);
    EXPECT_EQ(view(s->ours)[0].has_ball, has) << ball.x << ", " << ball.y;
  }
}

namespace {

// A kick by robot 5 standing behind the ball at the origin; the detections as a camera at (cx, cy)
// 4 m up reports them: a ball in the air lands on the ground plane along the camera's ray (unless
// the vision reports the height: simulators).
struct KickScene {
  worldmodel::WorldBuilder w{{}};
  Noise noise;
  double t = 0;
  Vec2 camera{1.5, 1.0};
  explicit KickScene(bool calibrated) {
    w.set_geometry(*test::camera_geometry(camera.x, camera.y, 4.0, calibrated));
    for (; t < 0.5; t += kDt) see({noise(), noise()}, 0, false);
  }
  void see(Vec2 p, double z, bool report_z) {
    auto f = frame(0, t);
    add_robot(f, 5, {-0.12, 0}, 0);
    const Vec2 seen = report_z ? p : camera + (p - camera) * (4.0 / (4.0 - z));
    add_ball(f, {seen.x + noise(), seen.y + noise()});
    if (report_z) view_mut(f->balls)[0].z = z;
    w.add_frame(*f);
  }
};

}  // namespace

TEST(BallFilter, AChipIsToldFromAFlatKickAndItsFlightFollowed) {
  // 4 m/s at 45 degrees towards +x: in the air for 0.58 s, up to 0.41 m.
  for (bool report_z : {false, true}) {
    KickScene s(true);
    const double t_kick = s.t - kDt / 2;
    const auto chip = model::ChipBall::kick(kBall, {0, 0}, 4.0, std::numbers::pi / 4, 0.0);
    tiki_msg_BallState ball{};
    for (int k = 0; k < 20; ++k, s.t += kDt) {
      const double tau = s.t - t_kick;
      s.see(chip.position(tau), chip.height(tau), report_z);
      ball = s.w.build(s.t)->ball;
    }
    EXPECT_EQ(s.w.kicks(), 1u) << report_z;
    ASSERT_EQ(s.w.chips(), 1u) << report_z;
    // Mid-flight, the state knows the ball's height and where it really is.
    const double tau = s.t - kDt - t_kick;
    EXPECT_NEAR(ball.z, chip.height(tau), 0.05) << report_z;
    EXPECT_NEAR(ball.pos.x, chip.position(tau).x, 0.05) << report_z;
  }
  // A flat kick is not a chip.
  KickScene s(true);
  const double t_kick = s.t - kDt / 2;
  const auto flat = model::FlatBall::kick(kBall, {0, 0}, 4.0, 0.0);
  for (int k = 0; k < 20; ++k, s.t += kDt) s.see(flat.position(s.t - t_kick), 0, false);
  EXPECT_EQ(s.w.kicks(), 1u);
  EXPECT_EQ(s.w.chips(), 0u);
}

// A ball the cameras lose beside a robot (the robot hides it from the camera above) is kept where
// it lay, unseen, while the robot stays there; a ball lost far from every robot is dropped after
// keep_lost_s.
TEST(BallFilter, ABallLostBesideARobotIsKeptWhereItLay) {
  for (const bool beside : {true, false}) {
    worldmodel::WorldBuilder w({});
    double t = 0;
    const Vec2 ball{1.0, 1.0};
    const Vec2 robot = beside ? Vec2{1.15, 1.0} : Vec2{3.0, 1.0};
    for (; t < 0.5; t += kDt) {
      auto f = frame(0, t);
      add_robot(f, 4, robot, std::numbers::pi);
      add_ball(f, ball);
      w.add_frame(*f);
      w.build(t);
    }
    for (; t < 2.5; t += kDt) {  // two seconds unseen
      auto f = frame(0, t);
      add_robot(f, 4, robot, std::numbers::pi);
      w.add_frame(*f);
      w.build(t);
    }
    const auto s = w.build(t - kDt);
    if (beside) {
      EXPECT_FALSE(s->ball.visible);
      EXPECT_NEAR(s->ball.pos.x, ball.x, 0.01);
      EXPECT_NEAR(s->ball.pos.y, ball.y, 0.01);
    } else {
      EXPECT_FALSE(s->ball.visible);
      EXPECT_EQ(s->ball.confidence, 0.0) << "dropped";
    }
  }
}
