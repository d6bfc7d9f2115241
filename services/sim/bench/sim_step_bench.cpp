// sim_step_bench: what one tiki-sim physics step costs with a full Division A match on the field
// (11 robots a side, all driving, bumping into each other and the ball, the ball kicked about),
// against the step period it must keep to run in real time on one core.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tiki/sim/world.hpp"

using namespace tiki;

namespace {

// A third of the robots chase the ball, facing it; the others drive patterns of their own. Half
// of them kick whatever they touch, the other half dribble it.
void drive(sim::World& world, double t) {
  for (const auto& r : world.robots()) {
    auto* robot = world.find(r.team, r.id);
    const double phase = r.id + (r.team == sim::Team::Blue ? 0 : 7);
    const model::Vec2 to_ball = world.ball().pos - r.pos;
    if (r.id % 3 == 0 && to_ball.norm() > 1e-6) {
      const model::Vec2 v = to_ball.unit() * 2.5;
      robot->command.frame = sim::RobotCommand::Frame::Global;
      robot->command.v1 = v.x;
      robot->command.v2 = v.y;
      robot->command.angular = 4.0 * model::wrap_angle(std::atan2(to_ball.y, to_ball.x) - r.heading);
    } else {
      robot->command.frame = sim::RobotCommand::Frame::Local;
      robot->command.v1 = 1.5 + 1.5 * std::sin(0.9 * t + phase);
      robot->command.v2 = 0.8 * std::cos(0.6 * t + phase);
      robot->command.angular = 2.0 * std::sin(0.4 * t + 2 * phase);
    }
    robot->command.kick_speed = r.id % 2 == 0 ? 4.0 : 0.0;
    robot->command.kick_angle = r.id % 4 == 0 ? 0.6 : 0.0;
    robot->command.dribbler = r.id % 2 == 1 ? 300.0 : 0.0;
  }
}

}  // namespace

int main() {
  sim::WorldConfig wc = sim::WorldConfig::division(sim::Division::A);
  wc.robots_per_team = 11;
  sim::World world(wc);
  const double seconds = 120.0;
  const int steps = static_cast<int>(seconds * wc.step_hz);
  const int per_frame = static_cast<int>(wc.step_hz / 60);
  std::vector<double> cost_us;
  cost_us.reserve(steps / per_frame);
  for (int i = 0; i < steps; i += per_frame) {
    drive(world, world.time());
    if (i % 800 == 0) {  // every 4 s the ball is thrown back in, fast
      sim::Ball b;
      b.pos = {0.0, 0.0};
      b.vel = {4.0 * std::cos(i * 0.37), 3.0 * std::sin(i * 0.53)};
      world.set_ball(b);
    }
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < per_frame; ++k) world.step();
    const auto t1 = std::chrono::steady_clock::now();
    cost_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / per_frame);
  }
  std::sort(cost_us.begin(), cost_us.end());
  double sum = 0;
  for (double c : cost_us) sum += c;
  const double mean = sum / static_cast<double>(cost_us.size());
  const double median = cost_us[cost_us.size() / 2];
  const double p99 = cost_us[cost_us.size() * 99 / 100];
  const double period_us = 1e6 / wc.step_hz;
  std::printf("tiki-sim physics step, %d robots (11 a side), %.0f Hz steps, %.0f s simulated, "
              "%llu kicks\n",
              static_cast<int>(world.robots().size()), wc.step_hz, world.time(),
              static_cast<unsigned long long>(world.kicks()));
  std::printf("  step cost: mean %.2f us, median %.2f us, p99 %.2f us, worst %.2f us\n", mean,
              median, p99, cost_us.back());
  std::printf("  step period %.0f us: the physics takes %.2f%% of one core (p99 %.2f%%)\n",
              period_us, 100 * mean / period_us, 100 * p99 / period_us);
  return 0;
}
