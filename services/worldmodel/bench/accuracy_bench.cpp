// worldmodel_bench: the world model's accuracy against the simulator's ground truth.
// tiki-sim's world and cameras (4 cameras, 2 mm position noise) produce SSL-Vision packets; they are
// sent one frame (1/60 s) after capture (t_sent stamped then, on a Unix-like clock) and reach
// tiki-vision's decoder at once, and the
// world model predicts to the moment of publishing. Compared with the truth at that moment: ball
// position and velocity while it rolls, robot positions and velocities, and how many frames a kick
// takes to be detected. Prints the figures next to the targets (issue: 15 mm, 0.15 m/s, 10 mm,
// 0.1 m/s, 3 frames).
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/sim/vision.hpp"
#include "tiki/sim/world.hpp"
#include "tiki/vision/decoder.hpp"
#include "tiki/worldmodel/world_builder.hpp"

using namespace tiki;

namespace {

constexpr double kFrame = 1.0 / 60;
constexpr double kEpoch = 1.7e9;  // the cameras' clock: Unix-like seconds

struct Rms {
  double sum = 0;
  long n = 0;
  void add(double e) { sum += e * e, ++n; }
  double value() const { return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0; }
};

// Every robot but blue 0 (the kicker, standing at the centre) drives its own pattern: circles,
// speeding up and braking, turning.
void drive(sim::World& world, double t) {
  for (const auto& r : world.robots()) {
    if (r.team == sim::Team::Blue && r.id == 0) continue;
    auto* robot = world.find(r.team, r.id);
    const double phase = r.id + (r.team == sim::Team::Blue ? 0 : 7);
    robot->command.v1 = 1.2 + 0.8 * std::sin(0.7 * t + phase);
    robot->command.v2 = 0.4 * std::cos(0.5 * t + phase);
    robot->command.angular = 1.5 * std::sin(0.3 * t + 2 * phase);
    robot->command.kick_speed = 0;
  }
}

}  // namespace

int main() {
  sim::WorldConfig wc = sim::WorldConfig::division(sim::Division::A);
  sim::World world(wc);
  sim::VisionConfig vc;
  vc.position_noise = 0.002;
  vc.orientation_noise = 0.01;
  sim::VisionBuilder cameras(wc, vc);
  BadInput bad("bench");
  vision::Decoder decoder(bad);
  worldmodel::Settings ws;
  ws.filter.robot_sigma_pos = 0.002;
  ws.filter.ball_sigma_pos = 0.002;
  ws.ball = wc.ball;
  worldmodel::WorldBuilder wm(ws);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  // The kicker waits at the centre, facing +x.
  sim::Robot* kicker = world.find(sim::Team::Blue, 0);
  kicker->pos = {-0.5, 0.0};
  kicker->heading = 0;
  kicker->command = {};

  Rms ball_pos, ball_vel, robot_pos, robot_vel, all_pos, all_vel;
  std::vector<int> kick_frames;
  struct Pending {  // packets in flight for one frame of latency
    std::vector<std::string> bytes;
    double t_receive;
    double t_sim;
  };
  std::vector<Pending> in_flight;
  int steps_per_frame = static_cast<int>(std::lround(wc.step_hz * kFrame));
  double next_ball = 1.0, kick_at = -1, t_teleport = -1;
  std::uint64_t kicks_seen = 0;
  int frames_since_kick = -1;
  const double duration = 60.0;
  std::vector<sim::Ball> ball_history;

  for (int frame = 0; frame * kFrame < duration; ++frame) {
    const double t = frame * kFrame;
    drive(world, t);
    // Every 4 s the ball is set rolling somewhere open; every 10 s blue 0 kicks it.
    if (t >= next_ball) {
      sim::Ball b;
      b.pos = {-3.0 + 6.0 * u(rng), -2.5 + 5.0 * u(rng)};
      const double a = 6.283 * u(rng), v = 1.0 + 2.5 * u(rng);
      b.vel = {v * std::cos(a), v * std::sin(a)};
      b.sliding = false;
      world.set_ball(b);
      t_teleport = t;
      next_ball += 4.0;
    }
    if (std::fmod(t + 1e-9, 10.0) < kFrame && t > 5) {
      // A still ball at the kicker's front; half a second later it kicks at 5 m/s.
      sim::Ball b;
      b.pos = kicker->pos + model::Vec2{wc.robot.radius + wc.ball.radius + 0.002, 0.0};
      world.set_ball(b);
      t_teleport = t;
      kick_at = t + 0.5;
      next_ball = t + 4.0;
    }
    if (kick_at >= 0 && t >= kick_at) kicker->command.kick_speed = 5.0;
    const std::uint64_t kicks_before = world.kicks();
    for (int k = 0; k < steps_per_frame; ++k) world.step();
    if (kick_at >= 0 && world.kicks() > kicks_before) {
      frames_since_kick = 0;
      kick_at = -1;
      kicker->command.kick_speed = 0;
    }

    // Captured now; the camera's processing takes a frame, so it is sent (and stamped, as
    // SSL-Vision stamps t_sent) a frame later and arrives at once: a sender on our clock whose
    // latency is its own, which the vision's clock model keeps.
    Pending p{{}, kEpoch + world.time() + kFrame, world.time()};
    for (auto& w : cameras.frame(world)) {
      w.mutable_detection()->set_t_capture(kEpoch + world.time());
      w.mutable_detection()->set_t_sent(kEpoch + world.time() + kFrame);
      p.bytes.push_back(w.SerializeAsString());
    }
    in_flight.push_back(std::move(p));
    if (in_flight.size() < 2) continue;
    const Pending arrived = in_flight.front();
    in_flight.erase(in_flight.begin());
    bool publish = false;
    for (const auto& bytes : arrived.bytes) {
      const auto d = decoder.decode({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()},
                                    arrived.t_receive, "sim");
      if (!d.frame) continue;
      publish = wm.add_frame(**d.frame) || publish;
    }
    if (!publish) continue;
    const auto state = wm.build(arrived.t_receive);  // predicted to now: the truth is now
    if (t < 1.0) continue;
    const sim::Ball& b = world.ball();
    if (frames_since_kick >= 0) {
      ++frames_since_kick;
      if (wm.kicks() > kicks_seen) {
        kick_frames.push_back(frames_since_kick);
        frames_since_kick = -1;
      } else if (frames_since_kick > 30) {
        kick_frames.push_back(99);
        frames_since_kick = -1;
      }
    }
    kicks_seen = wm.kicks();
    const double speed = b.vel.norm();
    // Rolling freely: not just placed, not against a robot or a wall (bounces are not modelled).
    bool disturbed = t - t_teleport < 0.25 || std::abs(b.pos.x) > wc.field.half_length() ||
                     std::abs(b.pos.y) > wc.field.half_width();
    for (const auto& r : world.robots()) disturbed = disturbed || (r.pos - b.pos).norm() < 0.3;
    if (!b.sliding && !b.airborne() && speed > 0.2 && !disturbed && state->ball.visible) {
      ball_pos.add(std::hypot(state->ball.pos.x - b.pos.x, state->ball.pos.y - b.pos.y));
      ball_vel.add(std::hypot(state->ball.vel.x - b.vel.x, state->ball.vel.y - b.vel.y));
    }
    for (const auto& r : view(state->ours)) {  // we are blue, defending -x: league frame
      const auto* truth = world.find(sim::Team::Blue, r.id);
      if (truth == nullptr || !r.visible) continue;
      bool bumped = std::abs(truth->pos.x) > sim::wall_x(wc.field) - 0.2 ||
                    std::abs(truth->pos.y) > sim::wall_y(wc.field) - 0.2;
      for (const auto& o : world.robots()) {
        bumped = bumped || (&o != truth && (o.pos - truth->pos).norm() < 2 * wc.robot.radius + 0.05);
      }
      const double ep = std::hypot(r.pos.x - truth->pos.x, r.pos.y - truth->pos.y);
      const double ev = std::hypot(r.vel.x - truth->vel.x, r.vel.y - truth->vel.y);
      all_pos.add(ep);
      all_vel.add(ev);
      if (bumped) continue;  // collisions change speed in one step: no filter follows that at once
      robot_pos.add(ep);
      robot_vel.add(ev);
    }
  }

  int worst_kick = 0;
  for (int f : kick_frames) worst_kick = std::max(worst_kick, f);
  auto line = [](const char* what, double value, double target, const char* unit) {
    std::printf("  %-34s %8.4f %-4s (target <= %.3f)  %s\n", what, value, unit, target,
                value <= target ? "ok" : "MISSED");
  };
  std::printf("world model accuracy against tiki-sim's truth: 4 cameras, 2 mm noise, 1 frame latency,\n"
              "%.0f s of play, %zu kicks\n", duration, kick_frames.size());
  line("ball position RMS while rolling", ball_pos.value() * 1000, 15, "mm");
  line("ball velocity RMS while rolling", ball_vel.value(), 0.15, "m/s");
  line("robot position RMS, driving freely", robot_pos.value() * 1000, 10, "mm");
  line("robot velocity RMS, driving freely", robot_vel.value(), 0.1, "m/s");
  std::printf("  %-34s %8.4f mm / %.4f m/s (collisions and walls included)\n", "robots, all samples",
              all_pos.value() * 1000, all_vel.value());
  line("kick detected after (worst)", worst_kick, 3, "frm");
  std::printf("  samples: ball %ld, robots %ld of %ld\n", ball_pos.n, robot_pos.n, all_pos.n);
  return 0;
}
