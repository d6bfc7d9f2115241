// sbip_bench: how well model/'s SBIP (the earliest time a robot can take a moving ball, with the
// physics file's nominal ball) predicts when a robot in tiki-sim actually reaches a kicked ball.
// Each trial: a robot kicks a flat ball at a random speed and direction; a standing robot
// somewhere ahead is told SBIP's interception point and, after the robot class's reaction
// time, drives at it at full speed (as SBIP's robot does: it passes the point, it need not stop
// there), braking only once past it; the time of first
// contact (ball within robot radius + ball radius of its centre) is compared with SBIP's time.
// The sim's ball follows its own physics, so the gap is the prediction's error on a field that
// is not the model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "tiki/model/ball_flat.hpp"
#include "tiki/model/sbip.hpp"
#include "tiki/sim/world.hpp"

using namespace tiki;

namespace {

struct Stats {
  std::vector<double> err;  // s, actual - predicted
  void print(const char* what) const {
    if (err.empty()) return std::printf("  %-22s no samples\n", what), void();
    std::vector<double> a;
    double sum = 0;
    for (double e : err) a.push_back(std::abs(e)), sum += e;
    std::sort(a.begin(), a.end());
    std::printf("  %-22s n %3zu  |error| median %5.0f ms, p90 %5.0f ms, max %5.0f ms; mean "
                "signed %+5.0f ms\n",
                what, a.size(), 1000 * a[a.size() / 2], 1000 * a[a.size() * 9 / 10], 1000 * a.back(),
                1000 * sum / static_cast<double>(a.size()));
  }
};

}  // namespace

int main() {
  sim::WorldConfig wc = sim::WorldConfig::division(sim::Division::A);
  wc.robots_per_team = 0;
  const model::BallParams& ball = wc.ball;     // the nominal ball the predictors use
  const model::RobotParams& robot = wc.robot;  // the physics file's "ours"
  const double reach = robot.radius + ball.radius;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  Stats all, sliding, rolling;
  int trials = 0, predicted = 0, short_of_it = 0, passed = 0;
  for (; trials < 400; ++trials) {
    sim::World w(wc);
    const model::Vec2 kicker{-4.5 + u(rng), -2.0 + 4.0 * u(rng)};
    const double angle = -0.3 + 0.6 * u(rng);
    const double speed = 2.0 + 4.5 * u(rng);
    const model::Vec2 dir = model::Vec2::polar(1.0, angle);
    const model::Vec2 receiver =
        kicker + dir * (1.5 + 4.5 * u(rng)) + model::Vec2{-dir.y, dir.x} * (-1.5 + 3.0 * u(rng));
    w.add_robot(sim::Team::Blue, 0, kicker, angle);
    w.add_robot(sim::Team::Yellow, 0, receiver, 0.0);
    sim::Ball b;
    b.pos = kicker + dir * (robot.ball_at_dribbler(ball.radius) + 0.001);  // at the kicker's bar
    w.set_ball(b);
    w.find(sim::Team::Blue, 0)->command.kick_speed = speed;
    w.step();
    if (w.kicks() != 1) continue;
    w.remove_robot(sim::Team::Blue, 0);
    const double t0 = w.time();
    const auto flat = model::FlatBall::kick(ball, w.ball().pos, speed, angle);
    model::Interceptor in{robot, receiver, {}};
    model::SbipLimitsT<double> lim{wc.field};
    const auto res = model::sbip(flat, ball, in, lim);
    if (!res.found) continue;
    ++predicted;
    sim::Robot* r = w.find(sim::Team::Yellow, 0);
    double reached = -1;
    const model::Vec2 heading = (res.point - receiver).unit();
    while (w.time() - t0 < 10.0) {
      const double t = w.time() - t0;
      if ((w.ball().pos - r->pos).norm() <= reach + 1e-9) {
        reached = t;
        break;
      }
      r->command.frame = sim::RobotCommand::Frame::Global;
      const model::Vec2 d = res.point - r->pos;
      const double dist = d.norm();
      const bool past = d.dot(heading) <= 0;
      const double v = t < robot.reaction_time || past ? 0.0 : robot.max_speed;
      r->command.v1 = dist > 1e-6 ? v * d.x / dist : 0.0;
      r->command.v2 = dist > 1e-6 ? v * d.y / dist : 0.0;
      w.step();
    }
    if (reached < 0) {
      // The ball stopped before the point, or went by before the robot got there.
      const double s_point = (res.point - flat.origin).norm();
      ++((w.ball().pos - flat.origin).norm() < s_point ? short_of_it : passed);
      continue;
    }
    all.err.push_back(reached - res.t);
    (flat.sliding_at(res.t) ? sliding : rolling).err.push_back(reached - res.t);
  }
  std::printf("SBIP (nominal ball: slide %.2f, roll %.2f m/s^2, switch %.3f) against tiki-sim: "
              "%d flat kicks 2-6.5 m/s, %d with a predicted interception;\n"
              "  never reached: %d (the ball stopped short of the point), %d (it went by first)\n",
              ball.acc_slide, ball.acc_roll, ball.k_switch, trials, predicted, short_of_it, passed);
  all.print("all");
  sliding.print("taken while sliding");
  rolling.print("taken while rolling");
  return 0;
}
