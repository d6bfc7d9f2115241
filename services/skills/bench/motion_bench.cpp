// motion_bench: tiki-skills' motion against model/'s prediction of it, the figure the pass search
// and the world model count on. 1,000 random GO_TO moves of one robot from rest, closed loop on
// tiki-sim's world in process (sim_loop.hpp, 60 Hz): the simulated time until the pose is reached
// (within 2 cm and 2 degrees) against model/'s time_to_stop_at (reaction time plus the
// Trajectory2D to rest there) and time_to_reach (to pass through the target) for the same move.
// Prints the distribution of the ratios and how many moves stay within 1.10 and 1.15 of the model;
// then the same moves with 50 ms from command to effect, compensated by the skills and not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "percentile.hpp"
#include "sim_loop.hpp"
#include "tiki/model/robot_motion.hpp"

namespace {

using namespace tiki;
using model::Vec2;
using skills::bench::pct;

constexpr int kMoves = 1000;
constexpr double kTimeout = 8.0;                          // s of simulated time per move
constexpr double kLatency = 0.05;                         // s from command to effect (a radio link)

double share_within(const std::vector<double>& v, double limit) {
  const auto n = std::count_if(v.begin(), v.end(), [&](double r) { return r <= limit; });
  return 100.0 * static_cast<double>(n) / static_cast<double>(v.size());
}

void print(const char* name, const std::vector<double>& v) {
  std::printf("  %-40s p10 %.2f  p50 %.2f  p90 %.2f  p99 %.2f  max %.2f  within 1.10: %.1f%%  within 1.15: %.1f%%\n",
              name, pct(v, 0.1), pct(v, 0.5), pct(v, 0.9), pct(v, 0.99), pct(v, 1.0),
              share_within(v, 1.10), share_within(v, 1.15));
}

// The moves with the given command latency (s) in the simulator, the skills compensating
// `compensated` of it.
void run(double latency, double compensated) {
  std::mt19937 rng(21);
  // Clear of both defense areas (a target there is moved out of it) and of the walls.
  std::uniform_real_distribution<double> ux(-3.8, 3.8), uy(-4.0, 4.0), ua(-std::numbers::pi, std::numbers::pi);
  std::vector<double> vs_stop, vs_reach, distances;
  int timeouts = 0;
  for (int m = 0; m < kMoves; ++m) {
    const Vec2 start{ux(rng), uy(rng)};
    Vec2 target{ux(rng), uy(rng)};
    while (model::distance(start, target) < 0.3) target = {ux(rng), uy(rng)};
    const double heading = ua(rng);
    skills::testing::SimLoop loop(latency);
    loop.settings.command_latency = compensated;
    loop.world().add_robot(sim::Team::Blue, 1, start, ua(rng));
    sim::Ball ball;
    ball.pos = {0.0, 4.6};  // out of the way, off the touch line
    loop.world().set_ball(ball);
    const double reached = skills::testing::time_to_pose(loop, 1, target, heading, kTimeout);
    if (reached < 0) {
      ++timeouts;
      continue;
    }
    const model::RobotParams& p = loop.settings.robot;
    vs_stop.push_back(reached / model::time_to_stop_at(p, start, Vec2{}, target));
    vs_reach.push_back(reached / model::time_to_reach(p, start, Vec2{}, target));
    distances.push_back(model::distance(start, target));
  }
  std::printf("%d random GO_TO moves from rest, %.1f to %.1f m; command latency %.0f ms, compensated %.0f ms:\n",
              kMoves, pct(distances, 0.0), pct(distances, 1.0), 1e3 * latency, 1e3 * compensated);
  print("over time_to_stop_at (to rest there)", vs_stop);
  print("over time_to_reach (to pass through it)", vs_reach);
  std::printf("  not reached within %.0f s: %d\n", kTimeout, timeouts);
}

}  // namespace

int main() {
  std::printf("motion_bench: tiki-sim in process at 60 Hz; simulated time to the pose (2 cm, 2 deg) over\n"
              "model/'s time for the same move\n");
  run(0.0, 0.0);
  run(kLatency, kLatency);  // the radio's latency, compensated
  run(kLatency, 0.0);       // the same, not compensated: the reference
  return 0;
}
