// The referee's view through the cameras (vision_truth.hpp) against tiki-sim's ground truth, with
// the Realistic profile's cameras: where the ball and the robots are, kicks, who made them and how
// fast, a ball at the wall never beyond it, a ball put elsewhere never a kick.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "realistic_cameras.hpp"
#include "tiki/common/bad_input.hpp"
#include "tiki/gc/vision_truth.hpp"
#include "tiki/sim/vision.hpp"
#include "tiki/sim/world.hpp"

using namespace tiki;

namespace {

constexpr double kEpoch = 1.7e9;  // the cameras' clock: Unix-like seconds, as ours

struct Rig {
  sim::WorldConfig wc = [] {
    auto c = sim::WorldConfig::division(sim::Division::A);
    c.robots_per_team = 2;
    return c;
  }();
  sim::World world{wc};
  sim::VisionBuilder cameras{wc, gc::testing::realistic_cameras()};
  BadInput bad{"vision_truth_test"};
  gc::VisionTruth seen{Physics{}, bad};
  std::optional<gc::Truth> last;

  Rig() {
    const model::Vec2 places[] = {{-3.0, -2.0}, {-1.5, -3.0}, {3.0, -2.0}, {2.0, -3.2}};
    for (std::size_t k = 0; k < world.robots().size(); ++k) {
      const auto& r = world.robots()[k];
      world.find(r.team, r.id)->pos = places[k];
    }
  }
  // s of simulated time at 200 Hz, 60 Hz frames; each seen truth handed to check.
  void run(double s, const std::function<void(const gc::Truth&)>& check = {}) {
    for (double end = world.time() + s; world.time() < end;) {
      world.step();
      if (world.steps() % 3 != 0) continue;
      for (auto& w : cameras.frame(world)) {
        if (w.has_detection()) {
          w.mutable_detection()->set_t_capture(kEpoch + w.detection().t_capture());
          w.mutable_detection()->set_t_sent(kEpoch + w.detection().t_sent());
        }
        const std::string bytes = w.SerializeAsString();
        if (auto t = seen.add({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()},
                              kEpoch + world.time(), "test")) {
          last = t;
          if (check) check(*t);
        }
      }
    }
  }
  void roll(model::Vec2 from, model::Vec2 vel) {
    sim::Ball b;
    b.pos = from;
    b.vel = vel;
    world.set_ball(b);
  }
};

}  // namespace

TEST(VisionTruth, TheBallAndTheRobotsWhereTheTruthHasThem) {
  Rig rig;
  rig.roll({-1.0, 1.0}, {1.5, 0.3});
  double worst_ball = 0, worst_robot = 0;
  rig.run(2.0, [&](const gc::Truth& t) {
    if (rig.world.time() < 0.3) return;
    worst_ball = std::max(worst_ball, (t.ball - rig.world.ball().pos).norm());
    for (const auto& r : t.robots) {
      const auto* truth = rig.world.find(r.team == gc::Team::Blue ? sim::Team::Blue : sim::Team::Yellow, r.id);
      ASSERT_NE(truth, nullptr);
      worst_robot = std::max(worst_robot, (r.pos - truth->pos).norm());
    }
  });
  ASSERT_TRUE(rig.last);
  EXPECT_EQ(rig.last->robots.size(), 4u);
  EXPECT_LT(worst_ball, 0.05);  // the cameras' 2 cm offsets and 1.4 mm noise, a frame's motion
  EXPECT_LT(worst_robot, 0.05);
}

TEST(VisionTruth, AKickCountedForItsKickerAsTheSimulatorCountsIt) {
  Rig rig;
  sim::Robot* kicker = rig.world.find(sim::Team::Yellow, 1);
  kicker->pos = {0.0, 0.0};
  kicker->heading = 0;
  rig.roll({kicker->pos.x + rig.wc.robot.ball_at_dribbler(rig.wc.ball.radius) + 0.001, 0.0}, {});
  rig.run(0.5);
  kicker->command.kick_speed = 6.0;
  rig.run(0.1);
  kicker->command.kick_speed = 6.0;
  rig.run(1.0);
  ASSERT_EQ(rig.world.kicks(), 1u);
  ASSERT_TRUE(rig.last);
  EXPECT_EQ(rig.last->kicks, 1u);
  EXPECT_EQ(rig.last->last_kick_team, gc::Team::Yellow);
  EXPECT_EQ(rig.last->last_kick_id, 1);
  // Its speed from the ball's way over the kick's first tenth of a second (which slows it a little).
  EXPECT_NEAR(rig.last->last_kick_speed, rig.world.last_kick_speed(), 0.3);
}

TEST(VisionTruth, ABallAtTheWallIsNeverSeenBeyondItAndABallPutElsewhereIsNoKick) {
  Rig rig;
  const auto& f = rig.wc.field;
  const double wall = f.half_width() + f.boundary;
  double furthest = 0;
  // Fast at the wall beyond the touch line, where the filter's prediction would run on through it.
  rig.roll({1.0, 3.0}, {0.0, 5.0});
  rig.run(1.5, [&](const gc::Truth& t) { furthest = std::max(furthest, std::abs(t.ball.y)); });
  EXPECT_LE(furthest, wall);
  EXPECT_GT(furthest, wall - 0.1);  // it did get there
  // Put at a robot's bar right under a camera (which then sees the robot but not the ball), then
  // metres away: the cameras see it jump; nobody kicked.
  sim::Robot* r = rig.world.find(sim::Team::Blue, 0);
  r->pos = {-3.0, -2.25};
  r->heading = 0;
  for (int k = 0; k < 4; ++k) {
    rig.roll(r->pos + model::Vec2{rig.wc.robot.ball_at_dribbler(rig.wc.ball.radius) + 0.001, 0.0}, {});
    rig.run(1.0);
    rig.roll({-1.0 + 0.5 * k, -1.0 - 0.4 * k}, {});
    rig.run(1.0);
  }
  ASSERT_TRUE(rig.last);
  EXPECT_EQ(rig.world.kicks(), 0u);
  EXPECT_EQ(rig.last->kicks, 0u);
}
