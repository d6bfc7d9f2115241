// The world model measures the vision's delay from our robots' starts and takes what the stamps
// leave out off every capture time: on tiki-sim's world and cameras whose t_capture claims frames
// 25 ms fresher than they are (the ER-Force simulator's Realistic vision), its error against the
// truth comes back to what it is with honest stamps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/sim/vision.hpp"
#include "tiki/sim/world.hpp"
#include "tiki/vision/decoder.hpp"
#include "tiki/worldmodel/latency_estimator.hpp"
#include "tiki/worldmodel/world_builder.hpp"

using namespace tiki;
using worldmodel::Control;
using worldmodel::LatencyEstimator;
using worldmodel::RobotDetection;

namespace {

constexpr double kEpoch = 1.7e9;        // the cameras' clock: Unix-like seconds, as ours
constexpr double kVisionDelay = 0.035;  // s from capture to arrival
constexpr double kCommandDelay = 0.01;  // s from a command's issue to its effect (configured right)

// Detections of a robot that rests at the origin and is sent off along +x at t = 1 s, seen lag
// later than its set points say, each `frame` seconds.
std::vector<RobotDetection> start_seen(const std::vector<Control>& controls, double lag, double frame,
                                       const model::RobotParams& limits) {
  std::vector<RobotDetection> out;
  model::Vec2 p, v;
  double turn = 0;
  const double h = 0.001;
  double next = 0;
  for (double t = 0; t < 2.0; t += h) {
    if (t >= next) {
      out.push_back({p, 0.0, t + lag});  // what the robot did at t, stamped lag later
      next += frame;
    }
    const auto f = worldmodel::follow(v, turn, 0.0, worldmodel::in_effect(controls, t, 0.1), limits, h);
    p = p + (v + f.vel) * (0.5 * h);
    v = f.vel;
    turn = f.angular_vel;
  }
  return out;
}

// Rest, then set points ramping up to 1.5 m/s at 2 m/s^2 from t = 1 s (as tiki-skills sends them).
std::vector<Control> rest_then_go() {
  std::vector<Control> c;
  for (double t = 0; t < 2.0; t += 1.0 / 60) c.push_back({t, std::clamp(2.0 * (t - 1.0), 0.0, 1.5), 0.0, 0.0});
  return c;
}

// The set points sent by the time a detection stamped t arrives (10 ms later).
std::span<const Control> sent_by(const std::vector<Control>& controls, double t) {
  std::size_t n = 0;
  while (n < controls.size() && controls[n].t <= t + 0.01) ++n;
  return {controls.data(), n};
}

}  // namespace

TEST(Latency, AStartFromRestTellsHowLateTheCameraSawIt) {
  const model::RobotParams limits;
  const worldmodel::FilterSettings s;
  const auto controls = rest_then_go();
  for (double lag : {0.0, 0.025, 0.06}) {
    LatencyEstimator e;
    for (std::size_t id = 0; id < LatencyEstimator::kMinStarts; ++id) {
      for (const auto& d : start_seen(controls, lag, 1.0 / 60, limits)) {
        e.add(0, id, d, sent_by(controls, d.t), limits, s);
      }
    }
    EXPECT_EQ(e.starts(), LatencyEstimator::kMinStarts) << "lag " << lag;
    EXPECT_NEAR(e.stamp_error(), lag, 0.002) << "lag " << lag;
  }
}

TEST(Latency, ARobotAheadOfItsSetPointsNeverPutsACaptureAfterItsArrival) {
  const model::RobotParams limits;
  const worldmodel::FilterSettings s;
  const auto controls = rest_then_go();
  LatencyEstimator e;
  e.arrived(1.0, 1.01);  // frames arrive 10 ms after their stamps
  for (std::size_t id = 0; id < LatencyEstimator::kMinStarts; ++id) {
    for (const auto& d : start_seen(controls, -0.03, 1.0 / 60, limits)) e.add(0, id, d, sent_by(controls, d.t), limits, s);
  }
  EXPECT_EQ(e.starts(), LatencyEstimator::kMinStarts);
  EXPECT_NEAR(e.stamp_error(), -0.01, 1e-9);
  EXPECT_NEAR(e.vision_delay(), 0.0, 1e-9);
}

TEST(Latency, ARobotThatDoesNotFollowItsSetPointsIsNotRead) {
  const model::RobotParams limits;
  const worldmodel::FilterSettings s;
  const auto controls = rest_then_go();
  LatencyEstimator e;
  for (std::size_t id = 0; id < 4; ++id) {
    auto seen = start_seen(controls, 0.02, 1.0 / 60, limits);
    for (auto& d : seen) d.pos = model::Vec2{d.pos.x * 0.5, d.pos.x * 0.5};  // pushed off its path
    for (const auto& d : seen) e.add(0, id, d, sent_by(controls, d.t), limits, s);
  }
  EXPECT_EQ(e.starts(), 0u);
  EXPECT_EQ(e.rejected(), 4u);
  EXPECT_EQ(e.stamp_error(), 0.0);
}

namespace {

struct Errors {
  double robots_m = 0, ball_m = 0;  // position RMS against the truth, predicted to the arrival
  double stamp_error = 0;
  std::uint64_t starts = 0;
};

// Our six robots start and stop in their lanes; theirs drive in curves; the ball rolls freely.
// The cameras' frames reach the world model kVisionDelay after capture, stamped stamp_late later
// than they were captured; our commands reach it as they are sent.
Errors match(double stamp_late, bool measure) {
  sim::WorldConfig wc = sim::WorldConfig::division(sim::Division::A);
  wc.robots_per_team = 6;
  wc.command_latency = kCommandDelay;
  sim::World world(wc);
  sim::VisionConfig vc;
  vc.position_noise = 0.002;
  vc.orientation_noise = 0.01;
  vc.latency = kVisionDelay;
  vc.stamp_late = stamp_late;
  sim::VisionBuilder cameras(wc, vc);
  BadInput bad("latency_test");
  vision::Decoder decoder(bad);
  worldmodel::Settings ws;
  ws.filter.robot_sigma_pos = ws.filter.ball_sigma_pos = 0.002;
  ws.filter.command_latency_s = kCommandDelay;
  ws.measure_latency = measure;
  ws.ball = wc.ball;
  ws.ours = ws.theirs = wc.robot;
  worldmodel::WorldBuilder wm(ws);
  for (auto& r : world.robots()) {
    sim::Robot* robot = world.find(r.team, r.id);
    robot->pos = {r.team == sim::Team::Blue ? -3.0 : 2.0, -2.5 + 1.0 * r.id};
    robot->heading = 0;
  }

  struct Packet {
    std::string bytes;
    double t_sent;  // s of simulated time
  };
  std::deque<Packet> in_flight;
  const int steps_per_frame = 3;  // 15 ms frames at tiki-sim's 200 Hz
  double rms_robots = 0, rms_ball = 0;
  int n_robots = 0, n_ball = 0;
  double next_ball = 0.5, t_placed = 0;
  for (int step = 0; world.time() < 40.0; ++step) {
    const double t = world.time();
    if (t >= next_ball) {  // the ball rolls off from the middle, somewhere open
      sim::Ball b;
      const double a = 0.7 * std::sin(3.1 * t);
      b.pos = {0.0, 0.0};
      b.vel = {2.5 * std::cos(a), 2.5 * std::sin(a)};
      world.set_ball(b);
      t_placed = t;
      next_ball += 2.5;
    }
    if (step % steps_per_frame == 0) {
      for (const auto& r : world.robots()) {
        sim::Robot* robot = world.find(r.team, r.id);
        sim::RobotCommand c;
        const double phase = r.id * 0.37;
        if (r.team == sim::Team::Blue) {
          // 1 s at rest, 1.2 s at 1.5 m/s, forth and back in turn.
          const double cycle = std::fmod(t + phase, 4.4);
          c.v1 = cycle < 1.0 ? 0.0 : cycle < 2.2 ? 1.5 : cycle < 3.2 ? 0.0 : -1.5;
          if (cycle >= 4.2) c.v1 = 0.0;
          tiki_msg_RobotCommand m{};
          m.robot_id = static_cast<std::uint8_t>(r.id);
          m.vel_forward = c.v1;
          m.t_issued = kEpoch + t;
          wm.set_command(m);
        } else {
          c.v1 = 1.0 + 0.5 * std::sin(1.3 * t + phase);
          c.v2 = 0.8 * std::cos(0.9 * t + phase);
          c.angular = 0.6 * std::sin(0.4 * t + phase);
        }
        world.command(*robot, c);
      }
      for (auto& w : cameras.frame(world)) {
        auto* d = w.mutable_detection();
        const double sent = d->t_sent();
        d->set_t_capture(kEpoch + d->t_capture());
        d->set_t_sent(kEpoch + sent);
        in_flight.push_back({w.SerializeAsString(), sent});
      }
    }
    world.step();
    bool publish = false;
    while (!in_flight.empty() && in_flight.front().t_sent <= world.time() + 1e-9) {
      const auto& p = in_flight.front();
      auto decoded = decoder.decode({reinterpret_cast<const std::uint8_t*>(p.bytes.data()), p.bytes.size()},
                                    kEpoch + world.time(), "sim");
      if (decoded.frame) publish = wm.add_frame(**decoded.frame) || publish;
      in_flight.pop_front();
    }
    if (!publish) continue;
    const auto state = wm.build(kEpoch + world.time());
    if (world.time() < 10.0) continue;  // a few starts measured first
    for (const auto* team : {&state->ours, &state->theirs}) {
      for (const auto& r : view(*team)) {
        const sim::Robot* truth = world.find(team == &state->ours ? sim::Team::Blue : sim::Team::Yellow, r.id);
        const double e = (model::Vec2{r.pos.x, r.pos.y} - truth->pos).norm();
        rms_robots += e * e, ++n_robots;
      }
    }
    const auto& b = world.ball();
    bool free = b.vel.norm() > 0.3 && world.time() - t_placed > 0.2;  // put back: a few frames to tell
    for (const auto& r : world.robots()) free = free && (r.pos - b.pos).norm() > 0.4;
    if (free) {
      const double e = (model::Vec2{state->ball.pos.x, state->ball.pos.y} - b.pos).norm();
      rms_ball += e * e, ++n_ball;
    }
  }
  EXPECT_GT(n_robots, 1000);
  EXPECT_GT(n_ball, 200);
  return {std::sqrt(rms_robots / std::max(n_robots, 1)), std::sqrt(rms_ball / std::max(n_ball, 1)),
          wm.stamp_correction(), wm.latency().starts()};
}

}  // namespace

TEST(Latency, VisionStampsThatLeaveOutPartOfItsDelayAreCorrected) {
  const Errors honest = match(0.0, true);
  const Errors late = match(0.025, false);
  const Errors corrected = match(0.025, true);
  std::printf("robots %.1f / %.1f / %.1f mm, ball %.1f / %.1f / %.1f mm (honest, late, late corrected); "
              "stamp error %.1f / %.1f ms from %llu / %llu starts\n",
              honest.robots_m * 1e3, late.robots_m * 1e3, corrected.robots_m * 1e3, honest.ball_m * 1e3,
              late.ball_m * 1e3, corrected.ball_m * 1e3, honest.stamp_error * 1e3, corrected.stamp_error * 1e3,
              static_cast<unsigned long long>(honest.starts), static_cast<unsigned long long>(corrected.starts));
  // Honest stamps: nothing to take off.
  EXPECT_NEAR(honest.stamp_error, 0.0, 0.004);
  EXPECT_GT(honest.starts, 20u);
  // Stamps 25 ms fresh: the world lags the truth by as much, until the measured error is taken off.
  EXPECT_GT(late.robots_m, 1.5 * honest.robots_m);
  EXPECT_GT(late.ball_m, 1.5 * honest.ball_m);
  EXPECT_NEAR(corrected.stamp_error, 0.025, 0.004);
  EXPECT_LT(corrected.robots_m, 1.1 * honest.robots_m + 0.0005);
  EXPECT_LT(corrected.ball_m, 1.1 * honest.ball_m + 0.0005);
}
