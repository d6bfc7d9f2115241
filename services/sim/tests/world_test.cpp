// The simulated world as a user of the simulator sees it: commanded robots move as commanded, in
// their own frame; balls roll to a stop where v^2/2a says (a: the sim's rolling resistance); robots push the ball and each other
// without overlapping; the walls keep the ball in; kicks and chips leave the front; same commands,
// same world; a ball shot into a goal stays in it, one shot at a post bounces back; robots stop at
// the goal walls; commands take effect after the command latency.
#include "tiki/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace tiki::sim;

namespace {

constexpr double kPi = std::numbers::pi;

WorldConfig empty_field() {
  WorldConfig c;
  c.robots_per_team = 0;
  return c;
}

void run(World& w, double seconds) {
  const auto n = static_cast<int>(std::lround(seconds / w.dt()));
  for (int i = 0; i < n; ++i) w.step();
}

Robot& only_robot(World& w, Vec2 pos, double heading) {
  EXPECT_TRUE(w.add_robot(Team::Blue, 0, pos, heading));
  return *w.find(Team::Blue, 0);
}

RobotCommand local(double forward, double left, double angular) {
  RobotCommand c;
  c.v1 = forward;
  c.v2 = left;
  c.angular = angular;
  return c;
}

Ball rolling_ball(Vec2 pos, Vec2 vel) {
  Ball b;
  b.pos = pos;
  b.vel = vel;
  return b;
}

}  // namespace

TEST(Robot, ConstantVelocityCoversTheCommandedDistance) {
  World w(empty_field());
  Robot& r = only_robot(w, {-3, 0}, 0.0);
  r.command = local(1.0, 0, 0);
  run(w, 1.0);
  // From rest, with the acceleration ramp: v t - v^2 / 2a (a: the motors' force over the mass).
  const double a = w.config().robot_sim.drive_force / w.config().robot_sim.mass;
  const double expected = 1.0 * 1.0 - 1.0 / (2 * a);
  EXPECT_NEAR(r.pos.x - -3.0, expected, 0.02 * expected);
  EXPECT_NEAR(r.pos.y, 0.0, 1e-9);
  EXPECT_NEAR(r.vel.norm(), 1.0, 1e-9);
  // At speed, one second is one metre.
  const double x1 = r.pos.x;
  run(w, 1.0);
  EXPECT_NEAR(r.pos.x - x1, 1.0, 0.01);
}

TEST(Robot, AccelerationAndSpeedAreLimited) {
  World w(empty_field());
  Robot& r = only_robot(w, {-5, 1}, 0.0);
  r.command = local(10.0, 0, 0);
  const SimRobotParams& p = w.config().robot_sim;
  run(w, 0.5);
  EXPECT_NEAR(r.vel.x, 0.5 * p.drive_force / p.mass, 0.01);
  run(w, 1.5);
  EXPECT_NEAR(r.vel.x, w.config().robot.max_speed, 1e-9);
  r.command = local(0, 0, 0);
  run(w, 0.5);
  EXPECT_NEAR(r.vel.x, w.config().robot.max_speed - 0.5 * p.brake_force / p.mass, 0.01);
}

TEST(Robot, LocalVelocityIsInTheRobotsFrame) {
  World w(empty_field());
  // Facing +y: forward is +y, left is -x.
  Robot& r = only_robot(w, {-3, -2}, kPi / 2);
  r.command = local(1.0, 0, 0);
  run(w, 2.0);
  EXPECT_NEAR(r.pos.x, -3.0, 1e-6);
  EXPECT_GT(r.pos.y, -2 + 1.5);
  r.command = local(0, 1.0, 0);
  const Vec2 before = r.pos;
  run(w, 2.0);
  EXPECT_LT(r.pos.x, before.x - 1.0);
  // Facing -x (pi): left is -y; a global command ignores the heading.
  r.heading = kPi;
  r.vel = {};
  r.command = local(0, 0.5, 0);
  const Vec2 b2 = r.pos;
  run(w, 1.0);
  EXPECT_LT(r.pos.y, b2.y - 0.3);
  EXPECT_NEAR(r.pos.x, b2.x, 1e-6);
  r.command.frame = RobotCommand::Frame::Global;
  r.command.v1 = 0.5;
  r.command.v2 = 0;
  r.vel = {};
  const Vec2 b3 = r.pos;
  run(w, 1.0);
  EXPECT_GT(r.pos.x, b3.x + 0.3);
}

TEST(Robot, ForwardWhileTurningDrivesACircle) {
  World w(empty_field());
  Robot& r = only_robot(w, {0, -1}, 0.0);
  r.command = local(1.0, 0, 1.0);  // radius v / w = 1 m
  run(w, 1.0);                     // past both ramps
  const Vec2 p0 = r.pos;
  const double h0 = r.heading;
  // The velocity turns with the robot: it stays tangent to the circle.
  EXPECT_NEAR(std::atan2(r.vel.y, r.vel.x), h0, 0.02);
  run(w, kPi);                                  // half a turn
  EXPECT_NEAR((r.pos - p0).norm(), 2.0, 0.02);  // the diameter
  EXPECT_NEAR(std::abs(wrap_angle(r.heading - h0)), kPi, 0.02);
  run(w, kPi);  // the other half brings it back
  EXPECT_NEAR((r.pos - p0).norm(), 0.0, 0.02);
}

TEST(Ball, RollsToAStopAtVSquaredOverTwoA) {
  World w(empty_field());
  const double v = 1.5, a = w.config().ball_sim.rolling_resistance * w.config().ball.gravity;
  w.set_ball(rolling_ball({-2, 1}, {v, 0}));
  run(w, v / a - 0.1);
  EXPECT_GT(w.ball().vel.norm(), 0.0);  // still rolling just before v / a
  run(w, 0.2);
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
  EXPECT_NEAR(w.ball().pos.x - -2.0, v * v / (2 * a), 1e-3);
  EXPECT_NEAR(w.ball().pos.y, 1.0, 1e-12);
  run(w, 1.0);
  EXPECT_NEAR(w.ball().pos.x - -2.0, v * v / (2 * a), 1e-3);  // and stays there
}

TEST(Ball, KickedBallSlidesThenRollsAsItsFrictionsSay) {
  World w(empty_field());
  const SimBallParams& p = w.config().ball_sim;
  const double g = w.config().ball.gravity;
  // Without spin it slides until the friction has spun it up: at 1 / (1 + k) of its speed.
  const double v0 = 3.0, vs = v0 / (1 + p.inertia_factor);
  Ball b = rolling_ball({-4, -3}, {v0, 0});
  b.sliding = true;
  w.set_ball(b);
  run(w, 30.0);
  const double expected = (v0 * v0 - vs * vs) / (2 * p.sliding_friction * g) +
                          vs * vs / (2 * p.rolling_resistance * g);
  EXPECT_NEAR(w.ball().pos.x - -4.0, expected, 0.01);
}

TEST(Ball, HitByARobotIsPushedNotOverlapped) {
  World w(empty_field());
  Robot& r = only_robot(w, {-0.5, 0.02}, 0.0);
  r.command = local(1.0, 0, 0);
  w.set_ball(rolling_ball({0, 0}, {0, 0}));
  // It comes into the mouth (0.02 m off the axis fits it) and meets the bar: the ball's centre
  // stays a ball radius ahead of the bar.
  const double reach = w.config().robot.ball_at_dribbler(w.config().ball.radius);
  double min_gap = 1e9;
  for (int i = 0; i < 300; ++i) {
    w.step();
    min_gap = std::min(min_gap, (w.ball().pos - r.pos).norm() - reach);
  }
  EXPECT_GE(min_gap, -1e-9);
  EXPECT_GT(w.ball().pos.x, 0.5);  // the robot carried it on
  // Once it stops, the ball runs on by itself (it bounced off the front).
  r.command = local(0, 0, 0);
  run(w, 2.0);
  EXPECT_GT((w.ball().pos - r.pos).norm(), reach + 0.05);
}

TEST(Ball, ARollingBallBouncesOffAStandingRobot) {
  World w(empty_field());
  Robot& r = only_robot(w, {1, 0}, kPi);
  w.set_ball(rolling_ball({0, 0}, {2.0, 0}));
  const double front = w.config().robot.ball_at_dribbler(w.config().ball.radius);
  bool back = false;
  for (int i = 0; i < 200; ++i) {
    w.step();
    back = back || w.ball().vel.x < 0;
    // It never comes nearer than the bar.
    EXPECT_GE((w.ball().pos - r.pos).norm(), front - 1e-9);
  }
  // Off the damped front it comes back (its forward spin then rolls it in again).
  EXPECT_TRUE(back);
  // A 46 g ball hardly moves a 2.5 kg robot, whose motors hold it still.
  EXPECT_NEAR(r.pos.x, 1.0, 1e-3);
  EXPECT_NEAR(r.vel.norm(), 0.0, 1e-9);
}

TEST(Ball, BouncesOffTheWallsAndStaysInside) {
  World w(empty_field());
  const Field& f = w.config().field;
  const double r = w.config().ball.radius;
  w.set_ball(rolling_ball({0, wall_y(f) - 0.5}, {0, 2.0}));
  bool bounced = false;
  for (int i = 0; i < 400; ++i) {
    w.step();
    EXPECT_LE(std::abs(w.ball().pos.y), wall_y(f) - r + 1e-9);
    if (w.ball().vel.y < 0) bounced = true;
  }
  EXPECT_TRUE(bounced);
  // Bounce in x as well, at the end wall (beside the goal).
  w.set_ball(rolling_ball({wall_x(f) - 0.2, 2.0}, {3.0, 0}));
  run(w, 0.5);
  EXPECT_LT(w.ball().vel.x, 0.0);
  EXPECT_LE(w.ball().pos.x, wall_x(f) - r);
}

TEST(Robot, RobotsDoNotOverlap) {
  World w(empty_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 1, {-1, 0}, 0.0));
  ASSERT_TRUE(w.add_robot(Team::Yellow, 1, {1, 0.05}, kPi));
  w.find(Team::Blue, 1)->command = local(2.0, 0, 0);
  w.find(Team::Yellow, 1)->command = local(2.0, 0, 0);
  double min_dist = 1e9;
  for (int i = 0; i < 400; ++i) {
    w.step();
    min_dist =
        std::min(min_dist, (w.find(Team::Blue, 1)->pos - w.find(Team::Yellow, 1)->pos).norm());
  }
  EXPECT_GE(min_dist, 2 * w.config().robot.radius - 1e-9);
}

TEST(Robot, RobotsStayInsideTheWalls) {
  World w(empty_field());
  Robot& r = only_robot(w, {5.5, 4}, 0.0);
  r.command = local(3.0, 3.0, 0);
  run(w, 3.0);
  EXPECT_NEAR(r.pos.x, wall_x(w.config().field) - w.config().robot.radius, 1e-9);
  EXPECT_NEAR(r.pos.y, wall_y(w.config().field) - w.config().robot.radius, 1e-9);
  // Pushed against the wall by another robot, it still stays inside.
  ASSERT_TRUE(w.add_robot(Team::Yellow, 0, {5.5, 0}, 0.0));
  ASSERT_TRUE(w.add_robot(Team::Yellow, 1, {5.0, 0}, 0.0));
  w.find(Team::Yellow, 1)->command = local(3.0, 0, 0);
  for (int i = 0; i < 600; ++i) {
    w.step();
    for (const Robot& o : w.robots()) {
      EXPECT_LE(o.pos.x, wall_x(w.config().field) - w.config().robot.radius + 1e-9);
    }
  }
  const double gap = (w.find(Team::Yellow, 0)->pos - w.find(Team::Yellow, 1)->pos).norm();
  EXPECT_GE(gap, 2 * w.config().robot.radius - 0.01);
}

TEST(Kick, FlatKickLeavesTheFrontAtTheKickSpeed) {
  World w(empty_field());
  Robot& r = only_robot(w, {0, 0}, kPi / 2);
  const double reach = w.config().robot.ball_at_dribbler(w.config().ball.radius);  // at the bar
  w.set_ball(rolling_ball({0, reach + 0.002}, {0, 0}));
  w.step();
  EXPECT_TRUE(r.ball_contact);
  EXPECT_EQ(w.kicks(), 0u);
  r.command.kick_speed = 4.0;
  w.step();
  EXPECT_EQ(w.kicks(), 1u);
  EXPECT_NEAR(w.ball().vel.x, 0.0, 1e-9);
  EXPECT_NEAR(w.ball().vel.y, 4.0, 1e-9);
  EXPECT_TRUE(w.ball().sliding);
  run(w, 0.5);
  EXPECT_FALSE(r.ball_contact);
  EXPECT_EQ(w.kicks(), 1u);  // gone: no second kick
  // Clamped to the kicker's limit (the robot spec's, 6.5 m/s by default) ...
  World w2(empty_field());
  Robot& r2 = only_robot(w2, {0, 0}, 0.0);
  w2.set_ball(rolling_ball({reach, 0}, {0, 0}));
  r2.command.kick_speed = 12.0;
  w2.step();
  EXPECT_NEAR(w2.ball().vel.x, w2.config().ball.max_speed, 1e-9);
  // ... whatever limit the spec gives.
  WorldConfig c3 = empty_field();
  c3.robot.kick_flat_max = 8.0;
  World w3(c3);
  Robot& r3 = only_robot(w3, {0, 0}, 0.0);
  w3.set_ball(rolling_ball({reach, 0}, {0, 0}));
  r3.command.kick_speed = 12.0;
  w3.step();
  EXPECT_NEAR(w3.ball().vel.x, 8.0, 1e-9);
}

// A kick's ball leaves at the kicker's speed plus the robot's own velocity (as on a real robot
// and in the ER-Force simulator): a robot driving onto the ball at 1 m/s kicks 5.6 m/s into 6.6.
TEST(Kick, TheRobotsOwnVelocityAddsToTheKick) {
  World w(empty_field());
  Robot& r = only_robot(w, {0, 0}, 0.0);
  r.vel = {1.0, 0.5};
  r.command = local(1.0, 0.5, 0);
  w.set_ball(rolling_ball({w.config().robot.ball_at_dribbler(w.config().ball.radius), 0}, {0, 0}));
  r.command.kick_speed = 5.6;
  w.step();
  ASSERT_EQ(w.kicks(), 1u);
  // (the ball's push slows the robot by a few cm/s in the kick's step)
  EXPECT_NEAR(w.ball().vel.x, 6.6, 0.05);
  EXPECT_NEAR(w.ball().vel.y, 0.5, 0.05);
  EXPECT_NEAR(w.last_kick_speed(), std::hypot(6.6, 0.5), 0.03);
}

// The bar sits in a mouth 1.5 cm behind the hull's front (as on the ER-Force simulator's robot): a ball that meets the hull beside the mouth is pushed but never kicked;
// one that comes in through the mouth touches the bar, its centre 0.086 m from the robot's, and is.
TEST(Kick, OnlyTheBarInItsMouthKicks) {
  WorldConfig c = empty_field();
  c.robot.center_to_dribbler = 0.0645;  // the ER-Force simulator's robot
  const double at_bar = c.robot.ball_at_dribbler(c.ball.radius);
  EXPECT_NEAR(at_bar, 0.086, 1e-9);
  ASSERT_LT(c.robot.center_to_dribbler, c.robot_sim.front_distance(c.robot) - 0.01);
  for (const double off : {0.0, 0.012, -0.012, 0.047, -0.05}) {
    World w(c);
    Robot& r = only_robot(w, {-0.5, off}, 0.0);
    r.command = local(0.8, 0, 0);
    r.command.kick_speed = 4.0;
    w.set_ball(rolling_ball({0, 0}, {0, 0}));
    double nearest = 1e9;
    for (int i = 0; i < 200 && w.kicks() == 0; ++i) {
      w.step();
      nearest = std::min(nearest, w.ball().pos.x - r.pos.x);
    }
    if (std::abs(off) < 0.0145) {  // the ball fits the mouth there
      EXPECT_EQ(w.kicks(), 1u) << off;
      EXPECT_NEAR(nearest, at_bar, 0.006) << off;  // the bar is flat
      EXPECT_GT(w.ball().vel.x, 4.0) << off;
    } else {
      EXPECT_EQ(w.kicks(), 0u) << off;  // the hull pushed it aside
    }
  }
}

TEST(Kick, OnlyTheFrontKicks) {
  World w(empty_field());
  Robot& r = only_robot(w, {0, 0}, 0.0);
  const double reach = w.config().robot.radius + w.config().ball.radius;  // touching the round body
  w.set_ball(rolling_ball({-reach, 0}, {0, 0}));  // behind the robot
  r.command.kick_speed = 4.0;
  w.step();
  EXPECT_FALSE(r.ball_contact);
  EXPECT_EQ(w.kicks(), 0u);
  w.set_ball(rolling_ball(Vec2::polar(1.0, 1.0) * reach, {0, 0}));  // 57 degrees off: the side
  w.step();
  EXPECT_EQ(w.kicks(), 0u);
}

TEST(Kick, ChipFliesOverRobotsAndLandsWhereAParabolaSays) {
  World w(empty_field());
  ASSERT_TRUE(w.add_robot(Team::Yellow, 0, {-1.0, 0}, kPi));  // in the way, 1 m ahead
  Robot& r = only_robot(w, {-2, 0}, 0.0);  // (after the add: robots live in a vector)
  const double reach = w.config().robot.ball_at_dribbler(w.config().ball.radius);  // at the bar
  w.set_ball(rolling_ball({-2 + reach, 0}, {0, 0}));
  r.command.kick_speed = 4.0;
  r.command.kick_angle = kPi / 4;
  w.step();
  r.command.kick_speed = 0;
  double max_z = 0, first_landing = 0;
  for (int i = 0; i < 400 && first_landing == 0; ++i) {
    w.step();
    max_z = std::max(max_z, w.ball().z);
    if (w.ball().hops > 0) first_landing = w.ball().pos.x - (-2 + reach);
  }
  const double g = w.config().ball.gravity;
  EXPECT_NEAR(max_z, 4.0 * 4.0 / 2 / (2 * g), 0.01);  // (v sin a)^2 / 2g
  EXPECT_NEAR(first_landing, 4.0 * 4.0 / g, 0.05);    // v^2 sin 2a / g
  run(w, 10.0);
  EXPECT_FALSE(w.ball().airborne());
  EXPECT_GT(w.ball().pos.x, -1.0 + 0.5);  // passed over the robot
}

TEST(Dribbler, HoldsATouchingBallWhileTheRobotMoves) {
  World w(empty_field());
  Robot& r = only_robot(w, {0, 0}, 0.0);
  const double reach = w.config().robot.ball_at_dribbler(w.config().ball.radius);  // at the bar
  w.set_ball(rolling_ball({reach, 0}, {0, 0}));
  r.command.dribbler = 500.0;
  w.step();
  ASSERT_TRUE(r.ball_contact);
  r.command.v1 = -0.5;  // backwards: the ball comes along
  run(w, 1.0);
  EXPECT_TRUE(r.ball_contact);
  EXPECT_LT(w.ball().pos.x, reach - 0.2);
  EXPECT_NEAR((w.ball().pos - r.pos).norm(), reach, w.config().robot_sim.contact_margin);
  // A hard turn pulls it off the dribbler.
  r.command = local(0, 0, 10.0);
  run(w, 1.0);
  EXPECT_FALSE(r.ball_contact);
}

TEST(World, StartFormationIsOnOwnHalvesWithoutOverlap) {
  for (Division d : {Division::A, Division::B}) {
    for (int n = 1; n <= kMaxRobotsPerTeam; ++n) {
      WorldConfig c = WorldConfig::division(d);
      c.robots_per_team = n;
      World w(c);
      ASSERT_EQ(w.robots().size(), static_cast<std::size_t>(2 * n));
      for (const Robot& r : w.robots()) {
        const double side = r.team == Team::Blue ? -1.0 : 1.0;
        EXPECT_GT(r.pos.x * side, c.markings.center_circle_radius) << n;
        EXPECT_LT(std::abs(r.pos.x), c.field.half_length());
        EXPECT_LT(std::abs(r.pos.y), c.field.half_width());
        EXPECT_NEAR(std::cos(r.heading), -side, 1e-9);  // facing the other half
        for (const Robot& o : w.robots()) {
          if (&o != &r) {
            EXPECT_GT((o.pos - r.pos).norm(), 2 * c.robot.radius) << n;
          }
        }
      }
      EXPECT_EQ(w.ball().pos.x, 0.0);
      EXPECT_EQ(w.ball().pos.y, 0.0);
    }
  }
}

TEST(World, SameCommandsGiveTheSameWorld) {
  auto play = [] {
    World w{WorldConfig{}};
    for (const Robot& r : w.robots()) {
      Robot* m = w.find(r.team, r.id);
      m->command = local(0.3 * (r.id + 1), 0.2 * r.id - 0.5, 0.7 - 0.2 * r.id);
      m->command.kick_speed = 3.0;
    }
    w.set_ball(rolling_ball({0, 0}, {-1.5, 0.4}));
    for (int i = 0; i < 2000; ++i) w.step();
    return w;
  };
  const World a = play(), b = play();
  ASSERT_EQ(a.robots().size(), b.robots().size());
  for (std::size_t i = 0; i < a.robots().size(); ++i) {
    EXPECT_EQ(a.robots()[i].pos.x, b.robots()[i].pos.x);
    EXPECT_EQ(a.robots()[i].pos.y, b.robots()[i].pos.y);
    EXPECT_EQ(a.robots()[i].heading, b.robots()[i].heading);
  }
  EXPECT_EQ(a.ball().pos.x, b.ball().pos.x);
  EXPECT_EQ(a.ball().pos.y, b.ball().pos.y);
  EXPECT_NEAR(a.time(), 10.0, 1e-9);
}

TEST(World, RobotsAreAddedAndRemovedById) {
  World w(empty_field());
  EXPECT_TRUE(w.add_robot(Team::Yellow, 3, {1, 1}, 0));
  EXPECT_TRUE(w.add_robot(Team::Blue, 5, {-1, 1}, 0));
  EXPECT_TRUE(w.add_robot(Team::Blue, 2, {-1, -1}, 0));
  EXPECT_FALSE(w.add_robot(Team::Blue, 2, {-2, -1}, 0));  // already there
  EXPECT_FALSE(w.add_robot(Team::Blue, kMaxRobotsPerTeam, {0, 0}, 0));
  ASSERT_EQ(w.robots().size(), 3u);
  EXPECT_EQ(w.robots()[0].id, 2);  // blue first, by id
  EXPECT_EQ(w.robots()[1].id, 5);
  EXPECT_EQ(w.robots()[2].team, Team::Yellow);
  EXPECT_TRUE(w.remove_robot(Team::Blue, 5));
  EXPECT_FALSE(w.remove_robot(Team::Blue, 5));
  EXPECT_EQ(w.find(Team::Blue, 5), nullptr);
}

namespace {

// A kicked (sliding, spinless) ball, as a shot leaves the kicker.
Ball shot(const World&, Vec2 pos, Vec2 vel) {
  Ball b = rolling_ball(pos, vel);
  b.sliding = true;
  return b;
}

}  // namespace

TEST(Goal, ABallShotIntoTheGoalStaysInside) {
  World w(empty_field());
  const Field& f = w.config().field;
  const double r = w.config().ball.radius;
  const double hl = f.half_length();
  // Straight at the back wall at the rules' limit, into a corner, and along the side wall, at
  // both goals.
  for (const double side : {1.0, -1.0}) {
    for (const Vec2 dir : {Vec2{1.0, 0.0}, Vec2{1.0, 0.12}, Vec2{1.0, -0.25}}) {
      SCOPED_TRACE(testing::Message() << "side " << side << " direction " << dir.x << ", " << dir.y);
      const Vec2 v = Vec2{side * dir.x, dir.y} * (6.5 / dir.norm());
      w.set_ball(shot(w, {side * (hl - 1.0), 0.0}, v));
      bool entered = false;
      double deepest = 0.0;
      for (int i = 0; i < 6 * 200; ++i) {
        w.step();
        const Ball& b = w.ball();
        if (std::abs(b.pos.x) > hl + r) entered = true;
        deepest = std::max(deepest, std::abs(b.pos.x));
        if (!entered) continue;
        // Inside the goal's inner rectangle, from the moment the whole ball crossed the line.
        EXPECT_GT(std::abs(b.pos.x), hl) << "left the goal after " << w.time() << " s";
        EXPECT_LE(std::abs(b.pos.y), f.goal_width / 2 - r + 1e-9);
        if (std::abs(b.pos.x) <= hl) break;
      }
      EXPECT_TRUE(entered);
      EXPECT_LE(deepest, hl + f.goal_depth - r + 1e-9) << "went through the back wall";
      EXPECT_LT(w.ball().vel.norm(), 1e-9) << "still moving after 6 s";
      EXPECT_TRUE(w.in_goal(w.ball().pos));
    }
  }
}

TEST(Goal, ABallShotAtAPostBouncesBack) {
  World w(empty_field());
  const Field& f = w.config().field;
  const double r = w.config().ball.radius;
  const double hl = f.half_length();
  const double t = w.config().goal.wall_thickness;
  const double post_y = f.goal_width / 2 + t / 2;  // the side wall's centre line
  for (const double y_side : {1.0, -1.0}) {
    w.set_ball(shot(w, {hl - 1.0, y_side * post_y}, {4.0, 0.0}));
    double furthest = 0.0;
    bool back = false;
    for (int i = 0; i < 200; ++i) {
      w.step();
      furthest = std::max(furthest, w.ball().pos.x);
      if (w.ball().vel.x < 0) back = true;
    }
    EXPECT_TRUE(back);
    EXPECT_LE(furthest, hl - t / 2 - r + 1e-9);  // never inside the post
    // It keeps the walls' share of its speed: about half (less what it lost rolling there).
    EXPECT_LT(w.ball().pos.x, hl - 0.3);
  }
  // A ball rolling just outside the side wall along it passes the goal, outside.
  w.set_ball(shot(w, {hl - 0.5, post_y + t / 2 + r + 0.005}, {3.0, 0.0}));
  for (int i = 0; i < 200; ++i) {
    w.step();
    EXPECT_FALSE(w.in_goal(w.ball().pos));
  }
}

TEST(Goal, AChipOverTheGoalFliesOverTheBackWall) {
  World w(empty_field());
  const double hl = w.config().field.half_length();
  Ball b = rolling_ball({hl - 0.3, 0.0}, {3.0, 0.0});
  b.z = 0.5;
  b.vz = 1.0;
  w.set_ball(b);
  double furthest = 0.0;
  for (int i = 0; i < 100; ++i) {
    w.step();
    furthest = std::max(furthest, w.ball().pos.x);
  }
  EXPECT_GT(furthest, hl + w.config().field.goal_depth + w.config().goal.wall_thickness);
}

TEST(Goal, RobotsStopAtTheGoalWalls) {
  World w(empty_field());
  const Field& f = w.config().field;
  const double hl = f.half_length();
  const double rr = w.config().robot.radius;
  const double t = w.config().goal.wall_thickness;
  // Into the goal's mouth: it stops at the back wall.
  Robot& r = only_robot(w, {hl - 0.5, 0.0}, 0.0);
  r.command = local(2.0, 0, 0);
  run(w, 2.0);
  EXPECT_NEAR(r.pos.x, hl + f.goal_depth - rr, 1e-6);
  EXPECT_NEAR(r.vel.x, 0.0, 1e-9);
  // Sideways into a side wall from inside.
  r.command = local(0, 2.0, 0);
  run(w, 2.0);
  EXPECT_NEAR(r.pos.y, f.goal_width / 2 - rr, 1e-6);
  // Head on at the post from the field: it stops in front of it.
  r.pos = {hl - 1.0, f.goal_width / 2 + t / 2};
  r.vel = {};
  r.command = local(2.0, 0, 0);
  run(w, 2.0);
  EXPECT_NEAR(r.pos.x, hl - t / 2 - rr, 1e-6);
  // At the -x goal's side wall from behind the goal line, along y.
  r.pos = {-hl - f.goal_depth / 2, f.goal_width / 2 + t + rr + 0.3};
  r.heading = -kPi / 2;
  r.vel = {};
  r.command = local(2.0, 0, 0);
  run(w, 2.0);
  EXPECT_NEAR(r.pos.y, f.goal_width / 2 + t + rr, 1e-6);
}

TEST(CommandLatency, DelaysTheStartOfMotion) {
  for (const double latency : {0.0, 0.1, 0.25}) {
    SCOPED_TRACE(testing::Message() << "latency " << latency << " s");
    WorldConfig c = empty_field();
    c.command_latency = latency;
    World w(c);
    Robot& r = only_robot(w, {0, 0}, 0.0);
    w.command(r, local(1.0, 0, 0));
    EXPECT_EQ(r.latest_command().v1, 1.0);  // what a partial command would update
    double started = -1.0;
    for (int i = 0; i < 200 && started < 0; ++i) {
      w.step();
      if (r.vel.norm() > 0) started = w.time() - w.dt();  // the step it began in
    }
    RecordProperty("start_ms_at_latency_" + std::to_string(std::lround(latency * 1000)),
                   static_cast<int>(std::lround(started * 1000)));
    EXPECT_NEAR(started, latency, 1e-9);
    // Each later command waits as long: a stop sent now takes effect `latency` later.
    const double sent = w.time();
    w.command(r, local(0.0, 0, 0));
    double stopping = -1.0;
    double last_speed = r.vel.norm();
    for (int i = 0; i < 200 && stopping < 0; ++i) {
      w.step();
      if (r.vel.norm() < last_speed) stopping = w.time() - w.dt() - sent;
      last_speed = r.vel.norm();
    }
    EXPECT_NEAR(stopping, latency, 1e-9);
  }
}

// The robots' own watchdog: told nothing for command_timeout, a robot stops as its firmware would;
// a robot that keeps being told keeps going; a new command after the stop drives it again.
TEST(CommandTimeout, ARobotToldNothingStopsAsItsFirmwareWould) {
  WorldConfig c = empty_field();
  c.command_timeout = 0.1;
  World w(c);
  Robot& r = only_robot(w, {0, 0}, 0.0);
  RobotCommand go = local(1.0, 0, 0);
  go.dribbler = 100;
  w.command(r, go);
  double stopped = -1.0;
  for (int i = 0; i < 200 && stopped < 0; ++i) {
    w.step();
    if (r.command.v1 == 0 && r.command.dribbler == 0) stopped = w.time();
  }
  EXPECT_NEAR(stopped, 0.1, w.dt() + 1e-9) << "the command in effect became a stop";
  run(w, 1.0);
  EXPECT_LT(r.vel.norm(), 1e-9) << "and the robot came to rest";
  // Told every 50 ms, it never stops.
  w.command(r, go);
  for (int i = 0; i < 40; ++i) {
    run(w, 0.05);
    w.command(r, go);
    ASSERT_EQ(r.command.v1, 1.0) << "at " << w.time() << " s";
  }
  EXPECT_GT(r.vel.norm(), 0.9);
}
