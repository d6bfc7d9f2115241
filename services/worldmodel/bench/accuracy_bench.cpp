// worldmodel_bench: the world model's accuracy against the simulator's ground truth.
// tiki-sim's world (its own physics: a spinning ball whose carpet is not the nominal one, robots
// driven by motors, impulse collisions) and cameras (4, 2 mm position noise) produce SSL-Vision
// packets; they are sent one frame after capture (t_sent stamped then, on a Unix-like clock) and reach tiki-vision's decoder at once, and the world model predicts to the moment of
// publishing. Blue is ours: its commands reach the world model as control/command does. Compared
// with the truth at that moment: ball position and velocity while it rolls, robot positions and
// velocities (ours and theirs), how many frames a kick takes to be detected and a chip to be told
// from a flat kick, and the filter step's cost for 22 robots and a ball. Four runs: with and
// without our commands, with the vision's nominal ball model and with none (then the world model
// estimates the ball's decelerations). Prints the figures next to the targets.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/sim/vision.hpp"
#include "tiki/sim/world.hpp"
#include "tiki/vision/decoder.hpp"
#include "tiki/worldmodel/world_builder.hpp"

using namespace tiki;

namespace {

constexpr double kFrame = 1.0 / 60;
constexpr double kEpoch = 1.7e9;  // the cameras' clock: Unix-like seconds
constexpr double kDuration = 120.0;
constexpr int kMissed = 99;       // frames: not detected within 30
constexpr int kAhead = 60;        // frames: the ball's prediction a second ahead

struct Rms {
  double sum = 0;
  long n = 0;
  void add(double e) { sum += e * e, ++n; }
  double value() const { return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0; }
};

struct Options {
  bool commands;         // our commands reach the world model
  bool ball_model_sent;  // the vision sends the nominal ball model (else: estimated)
};

struct Figures {
  Rms ball_pos, ball_vel, ours_pos, ours_vel, theirs_pos, theirs_vel, all_pos, all_vel;
  Rms ball_ahead;  // where a rolling ball will be kAhead later, by the ball model in use
  int worst_kick = 0, worst_chip = 0, flat_told_chip = 0, kicks = 0, chips = 0;
  std::vector<double> step_us;  // add_frame for every camera and build, per vision cycle
  model::BallParams ball;       // the ball model in use at the end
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
  }
}

// Robots driving freely: not against a wall or another robot (a collision changes the speed within
// one step; no filter follows that at once).
bool bumped(const sim::World& world, const sim::WorldConfig& wc, const sim::Robot& r) {
  bool b = std::abs(r.pos.x) > sim::wall_x(wc.field) - 0.2 || std::abs(r.pos.y) > sim::wall_y(wc.field) - 0.2;
  for (const auto& o : world.robots()) b = b || (&o != &r && (o.pos - r.pos).norm() < 2 * wc.robot.radius + 0.05);
  return b;
}

Figures run(const Options& opt) {
  Figures fig;
  sim::WorldConfig wc = sim::WorldConfig::division(sim::Division::A);
  wc.robots_per_team = 11;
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

  struct Pending {  // packets in flight for one frame of latency
    std::vector<std::string> bytes;
    double t_receive;
  };
  std::vector<Pending> in_flight;
  const int steps_per_frame = static_cast<int>(std::lround(wc.step_hz * kFrame));
  const double frame_s = steps_per_frame / wc.step_hz;  // the simulated time a frame takes
  double next_ball = 1.0, kick_at = -1, t_teleport = -1;
  bool chip_next = false, chip_now = false;
  std::uint64_t kicks_seen = 0, chips_seen = 0;
  int since_kick = -1;  // frames since the simulator's kick, until the world model saw it
  int since_chip = -1;  // ... until it told what kind of kick it was (or 30 frames passed)
  bool kick_done = false;
  struct Ahead {
    int frame;
    model::Vec2 predicted;
  };
  std::vector<Ahead> ahead;
  int last_disturbed = 0;

  for (int frame = 0; frame * kFrame < kDuration; ++frame) {
    const double t = frame * kFrame;
    drive(world, t);
    // Every 4 s the ball is set rolling somewhere open; every 5 s blue 0 kicks it, flat and chip
    // in turn.
    if (t >= next_ball) {
      sim::Ball b;
      b.pos = {-3.0 + 6.0 * u(rng), -2.5 + 5.0 * u(rng)};
      const double a = 2 * std::numbers::pi * u(rng), v = 1.0 + 2.5 * u(rng);
      b.vel = {v * std::cos(a), v * std::sin(a)};
      b.sliding = false;
      world.set_ball(b);
      t_teleport = t;
      next_ball += 4.0;
    }
    if (std::fmod(t + 1e-9, 5.0) < kFrame && t > 4) {
      // A still ball at the kicker's front; half a second later it kicks.
      sim::Ball b;
      b.pos = kicker->pos + model::Vec2{wc.robot.ball_at_dribbler(wc.ball.radius) + 0.001, 0.0};  // at its bar
      world.set_ball(b);
      t_teleport = t;
      kick_at = t + 0.5;
      next_ball = t + 4.0;
      chip_now = chip_next;
      chip_next = !chip_next;
    }
    if (kick_at >= 0 && t >= kick_at) {
      kicker->command.kick_speed = chip_now ? 4.0 : 5.0;
      kicker->command.kick_angle = chip_now ? std::numbers::pi / 4 : 0.0;
    }
    if (opt.commands) {  // what tiki-skills sends our robots, as control/command carries it
      for (const auto& r : world.robots()) {
        if (r.team != sim::Team::Blue) continue;
        tiki_msg_RobotCommand c{};
        c.robot_id = static_cast<std::uint8_t>(r.id);
        c.vel_forward = r.command.v1;
        c.vel_left = r.command.v2;
        c.vel_angular = r.command.angular;
        c.t_issued = kEpoch + world.time();
        wm.set_command(c);
      }
    }
    const std::uint64_t kicks_before = world.kicks();
    for (int k = 0; k < steps_per_frame; ++k) world.step();
    if (kick_at >= 0 && world.kicks() > kicks_before) {
      since_kick = since_chip = 0;
      kick_done = false;
      kick_at = -1;
      kicker->command.kick_speed = 0;
    }

    // Captured now; the camera's processing takes a frame, so it is sent (and stamped, as
    // SSL-Vision stamps t_sent) a frame later and arrives at once: a sender on our clock whose
    // latency is its own, which the vision's clock model keeps.
    Pending p{{}, kEpoch + world.time() + frame_s};
    for (auto& w : cameras.frame(world)) {
      w.mutable_detection()->set_t_capture(kEpoch + world.time());
      w.mutable_detection()->set_t_sent(kEpoch + world.time() + frame_s);
      p.bytes.push_back(w.SerializeAsString());
    }
    in_flight.push_back(std::move(p));
    if (in_flight.size() < 2) continue;
    const Pending arrived = in_flight.front();
    in_flight.erase(in_flight.begin());
    std::vector<vision::Decoded> decoded;
    for (const auto& bytes : arrived.bytes) {
      decoded.push_back(decoder.decode({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()},
                                       arrived.t_receive, "sim"));
    }
    bool publish = false;
    const auto start = std::chrono::steady_clock::now();
    for (auto& d : decoded) {
      if (d.geometry) {  // the cameras' calibrations; the ball model only when the run sends it
        if (!opt.ball_model_sent) (*d.geometry)->ball_models.has_straight_two_phase = false;
        wm.set_geometry(**d.geometry);
      }
      if (d.frame) publish = wm.add_frame(**d.frame) || publish;
    }
    if (!publish) continue;
    const auto state = wm.build(arrived.t_receive);  // predicted to now: the truth is now
    fig.step_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    if (t < 1.0) continue;
    const sim::Ball& b = world.ball();
    if (since_kick >= 0) {
      ++since_kick;
      if (!kick_done && wm.kicks() > kicks_seen) {
        fig.worst_kick = std::max(fig.worst_kick, since_kick);
        kick_done = true;
        ++fig.kicks;
      }
      if (!kick_done && since_kick > 30) fig.worst_kick = kMissed, kick_done = true;
      if (since_chip >= 0) {
        ++since_chip;
        const bool told = wm.chips() > chips_seen;
        if (chip_now && told) fig.worst_chip = std::max(fig.worst_chip, since_chip), ++fig.chips;
        if (!chip_now && told) ++fig.flat_told_chip;
        if (told || since_chip > 30) {
          if (chip_now && !told) fig.worst_chip = kMissed;
          since_chip = -1;
        }
      }
      if (kick_done && since_chip < 0) since_kick = -1;
    }
    kicks_seen = wm.kicks();
    chips_seen = wm.chips();
    const double speed = b.vel.norm();
    // Rolling freely: not just placed, not against a robot or a wall (bounces are not modelled).
    bool disturbed = t - t_teleport < 0.25 || std::abs(b.pos.x) > wc.field.half_length() ||
                     std::abs(b.pos.y) > wc.field.half_width();
    for (const auto& r : world.robots()) disturbed = disturbed || (r.pos - b.pos).norm() < 0.3;
    if (!b.sliding && !b.airborne() && speed > 0.2 && !disturbed && state->ball.visible) {
      fig.ball_pos.add(std::hypot(state->ball.pos.x - b.pos.x, state->ball.pos.y - b.pos.y));
      fig.ball_vel.add(std::hypot(state->ball.vel.x - b.vel.x, state->ball.vel.y - b.vel.y));
      const auto roll = model::FlatBall::from_state(wm.ball_params(), {state->ball.pos.x, state->ball.pos.y},
                                                    {state->ball.vel.x, state->ball.vel.y}, 1e9);
      ahead.push_back({frame + kAhead, roll.position(kAhead * frame_s)});
    }
    // A second later, if nothing touched the ball meanwhile.
    if (disturbed || b.airborne()) last_disturbed = frame;
    while (!ahead.empty() && ahead.front().frame <= frame) {
      if (ahead.front().frame == frame && last_disturbed <= frame - kAhead) {
        fig.ball_ahead.add((ahead.front().predicted - b.pos).norm());
      }
      ahead.erase(ahead.begin());
    }
    for (bool ours : {true, false}) {  // we are blue, defending -x: league frame
      for (const auto& r : view(ours ? state->ours : state->theirs)) {
        const auto* truth = world.find(ours ? sim::Team::Blue : sim::Team::Yellow, r.id);
        if (truth == nullptr || !r.visible) continue;
        const double ep = std::hypot(r.pos.x - truth->pos.x, r.pos.y - truth->pos.y);
        const double ev = std::hypot(r.vel.x - truth->vel.x, r.vel.y - truth->vel.y);
        fig.all_pos.add(ep);
        fig.all_vel.add(ev);
        if (bumped(world, wc, *truth)) continue;
        (ours ? fig.ours_pos : fig.theirs_pos).add(ep);
        (ours ? fig.ours_vel : fig.theirs_vel).add(ev);
      }
    }
  }
  fig.ball = wm.ball_params();
  return fig;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main() {
  const Options runs[] = {{true, false}, {true, true}, {false, false}, {false, true}};
  std::vector<Figures> figs;
  for (const auto& o : runs) figs.push_back(run(o));
  std::printf("world model accuracy against tiki-sim's truth: 22 robots, 4 cameras, 2 mm noise, 1 frame\n"
              "latency, %.0f s of play a run; the simulated carpet: slide 3.43, roll 0.34 m/s^2 (nominal 3.0, 0.3)\n\n",
              kDuration);
  std::printf("  %-36s %-8s %12s %12s %12s %12s\n", "", "target", "commands", "commands", "none", "none");
  std::printf("  %-36s %-8s %12s %12s %12s %12s\n", "", "", "estimated", "nominal", "estimated", "nominal");
  bool ok = true;
  auto row = [&](const char* what, double target, auto value, const char* fmt) {
    if (target >= 0) {
      std::printf("  %-36s %-8.3g", what, target);
    } else {
      std::printf("  %-36s %-8s", what, "-");
    }
    for (const auto& f : figs) {
      const double v = value(f);
      std::printf(fmt, v);
      std::printf("%s", target < 0 || v <= target ? " " : "!");
    }
    std::printf("\n");
    ok = ok && (target < 0 || value(figs[0]) <= target);
  };
  row("ball position RMS rolling, mm", 15, [](const Figures& f) { return f.ball_pos.value() * 1000; }, "%11.2f");
  row("ball velocity RMS rolling, m/s", 0.15, [](const Figures& f) { return f.ball_vel.value(); }, "%11.3f");
  row("ball a second ahead, RMS, mm", -1, [](const Figures& f) { return f.ball_ahead.value() * 1000; }, "%11.1f");
  row("our robots' position RMS, mm", 10, [](const Figures& f) { return f.ours_pos.value() * 1000; }, "%11.2f");
  row("our robots' velocity RMS, m/s", 0.1, [](const Figures& f) { return f.ours_vel.value(); }, "%11.3f");
  row("their robots' position RMS, mm", 10, [](const Figures& f) { return f.theirs_pos.value() * 1000; }, "%11.2f");
  row("their robots' velocity RMS, m/s", 0.1, [](const Figures& f) { return f.theirs_vel.value(); }, "%11.3f");
  row("kick detected after (worst), frames", 2, [](const Figures& f) { return double(f.worst_kick); }, "%11.0f");
  row("chip told after (worst), frames", 10, [](const Figures& f) { return double(f.worst_chip); }, "%11.0f");
  row("flat kicks told a chip", 0, [](const Figures& f) { return double(f.flat_told_chip); }, "%11.0f");
  row("filter step p99, us", 1000, [](const Figures& f) { return percentile(f.step_us, 0.99); }, "%11.1f");
  std::printf("  %-36s %-8s", "filter step p50 / max, us", "");
  for (const auto& f : figs) std::printf("  %4.0f / %4.0f", percentile(f.step_us, 0.5), percentile(f.step_us, 1.0));
  std::printf("\n  %-36s %-8s", "robots with collisions, mm / m/s", "");
  for (const auto& f : figs) std::printf("  %4.1f / %.3f", f.all_pos.value() * 1000, f.all_vel.value());
  std::printf("\n  %-36s %-8s", "ball decelerations used, m/s^2", "");
  for (const auto& f : figs) std::printf("   %.2f/%.3f", f.ball.acc_slide, f.ball.acc_roll);
  std::printf("\n  %-36s %-8s", "kicks seen / chips told", "");
  for (const auto& f : figs) std::printf("   %4d / %3d", f.kicks, f.chips);
  std::printf("\n  samples: ball %ld, our robots %ld, theirs %ld\n", figs[0].ball_pos.n, figs[0].ours_pos.n,
              figs[0].theirs_pos.n);
  std::printf("(!: beyond the target; the first column is the world model as the match runs it without a\n"
              " ball model from the vision: %s)\n", ok ? "every target met" : "a target MISSED");
  return 0;
}
