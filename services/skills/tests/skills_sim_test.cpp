// Closed loop on tiki-sim's world (sim_loop.hpp): poses reached, the ball's keep-off circle and
// the defense areas never entered on the way, flat kicks along their line, a chip's distance,
// the keeper in its area and on its goal line, saving shots, a placement within the rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim_loop.hpp"
#include "tiki/model/passing.hpp"
#include "tiki/model/robot_motion.hpp"
#include "tiki/model/rules.hpp"

using namespace tiki;
using skills::testing::intent;
using skills::testing::place_ball;
using skills::testing::state_of;
using skills::testing::to_rect;
using skills::testing::SimLoop;
using model::Vec2;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Kicks from `start` towards target; returns the angle of the ball's run off its line to the
// target (rad) and whether the ball moved before the kick.
struct KickResult {
  double off_line = 1e9;
  bool touched_early = false;
  bool kicked_state = false;
  double speed = 0;
  double kicked_after = -1;  // s of simulated time from the intent to the kick
};
KickResult kick_from(Vec2 start, double heading, Vec2 target, double seconds = 8.0, Vec2 ball = {0, 0},
                     double speed = 4.0) {
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 1, start, heading);
  place_ball(loop.world(), ball);
  KickResult res;
  std::uint64_t kicked_at = 0;
  Vec2 kicked_from;  // where the ball was when it was kicked (a held ball moves with the robot)
  loop.run(seconds, [&](skills::FrameCommands& f, double now) {
    auto in = intent(1, tiki_msg_INTENT_KICK, target.x, target.y, now);
    in.kick_kind = tiki_msg_KICK_FLAT;
    in.kick_speed = speed;
    f.set_intent(in);
    if (!loop.last().states.empty() && state_of(loop, 1).phase == tiki_msg_SKILL_KICKED) {
      res.kicked_state = true;
    }
  }, [&](const sim::World& w) {
    if (w.kicks() == 0 && model::distance(w.ball().pos, ball) > 1e-3) res.touched_early = true;
    if (w.kicks() > 0 && kicked_at == 0) {
      kicked_at = w.steps();
      res.kicked_after = w.time();
      kicked_from = w.ball().pos;
    }
    if (kicked_at > 0 && w.steps() == kicked_at + 2) {
      res.off_line = std::fabs(model::wrap_angle(w.ball().vel.angle() - (target - kicked_from).angle()));
      res.speed = w.ball().vel.norm();
    }
    return !(kicked_at > 0 && w.steps() > kicked_at + 40);  // long enough for the state to say so
  });
  return res;
}

}  // namespace

TEST(SkillsSim, PoseReachedWithin2cm) {
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 2, {-2.0, -1.0}, 0.0);
  place_ball(loop.world(), {3.0, 3.0});
  loop.run(5.0, [](skills::FrameCommands& f, double now) {
    auto in = intent(2, tiki_msg_INTENT_GO_TO, 1.5, 0.8, now);
    in.face_target = true;
    in.target_orientation = 1.0;
    f.set_intent(in);
  });
  const sim::Robot* r = loop.world().find(sim::Team::Blue, 2);
  EXPECT_LT(model::distance(r->pos, {1.5, 0.8}), 0.02);
  EXPECT_LT(std::fabs(model::wrap_angle(r->heading - 1.0)), 2 * kDeg);
  EXPECT_EQ(state_of(loop, 2).phase, tiki_msg_SKILL_DONE);
}

TEST(SkillsSim, APoseIsReachedInAtMost115PercentOfTheModelsTime) {
  // Short and long moves, straight and with a half turn: the pose (2 cm, 2 degrees) within 1.15
  // times model/'s time to be at rest there (time_to_stop_at), what the set plays' timing and the
  // free kicks count on (skills_motion_bench: 1,000 random moves, the largest ratio 1.13).
  struct Move {
    Vec2 from, to;
    double heading_from, heading_to;
  };
  const Move moves[] = {{{-2.0, -1.0}, {1.5, 0.8}, 0.0, 1.0},   {{0.0, 0.0}, {0.5, 0.0}, 0.0, 3.1},
                        {{-3.5, 3.0}, {3.5, -3.0}, 2.0, -1.0},  {{1.0, -2.0}, {0.2, -2.6}, -1.5, 1.5},
                        {{2.0, 1.0}, {-1.0, 1.2}, 0.0, 0.0}};
  for (const Move& m : moves) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 2, m.from, m.heading_from);
    place_ball(loop.world(), {0.0, 4.6});
    const double reached = skills::testing::time_to_pose(loop, 2, m.to, m.heading_to, 8.0);
    const double model_time = model::time_to_stop_at(loop.settings.robot, m.from, Vec2{}, m.to);
    ASSERT_GT(reached, 0.0) << "to " << m.to.x << ", " << m.to.y;
    EXPECT_LE(reached, 1.15 * model_time) << "to " << m.to.x << ", " << m.to.y << ": " << reached << " s, model "
                                          << model_time << " s";
  }
}

TEST(SkillsSim, WithFiftyMillisecondsOfCommandLatencyThePoseIsReachedWithoutOvershoot) {
  // Each command takes effect 50 ms after it was sent (a radio link). The skills, told so, drive
  // the robot from where its last command takes it by then: the pose within 1.15 times model/'s
  // time plus the latency, and less than half the overshoot past the target of skills not told.
  const Vec2 from{-2.0, -1.0}, to{1.5, 0.8};
  double past[2] = {0, 0};  // m beyond the target along the move: told, not told
  for (const int told : {1, 0}) {
    SimLoop loop(0.05);
    loop.settings.command_latency = told ? 0.05 : 0.0;
    loop.world().add_robot(sim::Team::Blue, 2, from, 0.0);
    place_ball(loop.world(), {0.0, 4.6});
    const Vec2 u = (to - from).unit();
    double reached = -1;
    loop.run(6.0, [&](skills::FrameCommands& f, double now) {
      auto in = intent(2, tiki_msg_INTENT_GO_TO, to.x, to.y, now);
      in.face_target = true;
      in.target_orientation = 1.0;
      f.set_intent(in);
    }, [&](const sim::World& w) {
      const sim::Robot* r = w.find(sim::Team::Blue, 2);
      past[told] = std::max(past[told], u.dot(r->pos - to));
      if (reached < 0 && model::distance(r->pos, to) < 0.02 && std::fabs(model::wrap_angle(r->heading - 1.0)) < 2 * kDeg) {
        reached = w.time();
      }
      return true;
    });
    const double model_time = model::time_to_stop_at(loop.settings.robot, from, Vec2{}, to) + 0.05;
    std::printf("command latency 50 ms, skills told %d: pose after %.2f s (model %.2f s), %.3f m past the target\n",
                told, reached, model_time, past[told]);
    if (told) {
      EXPECT_GT(reached, 0.0);
      EXPECT_LE(reached, 1.15 * model_time);
    }
  }
  EXPECT_LT(past[1], 0.5 * past[0]);
}

TEST(SkillsSim, KeepOffRadiusAroundTheBallNeverEntered) {
  for (double y : {0.0, 0.05, -0.2}) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 0, {-1.5, y}, 0.0);
    place_ball(loop.world(), {0, 0});
    double closest = 1e9;  // m, robot body to ball centre
    loop.run(5.0, [](skills::FrameCommands& f, double now) {
      auto in = intent(0, tiki_msg_INTENT_GO_TO, 1.5, 0.0, now);
      in.avoid_ball = true;
      in.keep_off_radius = 0.5;
      f.set_intent(in);
    }, [&](const sim::World& w) {
      const auto& r = w.robots().front();
      closest = std::min(closest, model::distance(r.pos, w.ball().pos) - w.config().robot.radius);
      return true;
    });
    EXPECT_GE(closest, 0.5) << "start y " << y;
    EXPECT_LT(model::distance(loop.world().robots().front().pos, {1.5, 0.0}), 0.02) << "start y " << y;
  }
}

TEST(SkillsSim, RoundTheBallOnTheFieldSideWhenItLiesByOurDefenseArea) {
  // In STOP, the ball at rest just beside our defense area's side: a robot passing it along that
  // side goes round it away from the area (the way round on the area's side is no way).
  const model::Field field = model::Field::division_a();
  const Vec2 ball{-5.08, -1.91};
  for (const Vec2 start : {Vec2{-2.4, -1.8}, Vec2{-4.0, -2.05}, Vec2{-4.4, -2.6}}) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 2, start, 3.1);
    place_ball(loop.world(), ball);
    double closest = 1e9, deepest = -1e9;
    loop.run(6.0, [](skills::FrameCommands& f, double now) {
      auto in = intent(2, tiki_msg_INTENT_GO_TO, -5.73, -2.0, now);
      in.avoid_ball = true;
      in.keep_off_radius = 0.56;
      in.max_speed = 1.2;
      f.set_intent(in);
    }, [&](const sim::World& w) {
      const auto& r = w.robots().front();
      closest = std::min(closest, model::distance(r.pos, w.ball().pos) - w.config().robot.radius);
      deepest = std::max(deepest, w.config().robot.radius - to_rect(r.pos, field.our_defense_area()));
      return true;
    });
    EXPECT_GE(closest, 0.5) << "start " << start.x << ", " << start.y;
    EXPECT_LT(deepest, 0.0) << "start " << start.x << ", " << start.y;
    const Vec2 end = loop.world().robots().front().pos;
    EXPECT_LT(model::distance(end, {-5.73, -2.0}), 0.25) << "ended at " << end.x << ", " << end.y;
  }
}

TEST(SkillsSim, DefenseAreasNeverEnteredOnTheWay) {
  const skills::Settings s;
  for (const bool theirs : {true, false}) {
    SimLoop loop;
    const double x = theirs ? 5.0 : -5.0;
    loop.world().add_robot(sim::Team::Blue, 3, {x, -2.4}, 0.0);
    place_ball(loop.world(), {0, 3});
    const model::Field f = loop.world().config().field;
    const auto area = theirs ? f.their_defense_area() : f.our_defense_area();
    double closest = 1e9;  // m, robot body to the area
    loop.run(8.0, [&](skills::FrameCommands& fc, double now) {
      fc.set_intent(intent(3, tiki_msg_INTENT_GO_TO, x, 2.4, now));
    }, [&](const sim::World& w) {
      closest = std::min(closest, to_rect(w.robots().front().pos, area) - s.robot.radius);
      return true;
    });
    EXPECT_GE(closest, theirs ? s.defense_margin - 0.02 : 0.0) << (theirs ? "theirs" : "ours");
    EXPECT_LT(model::distance(loop.world().robots().front().pos, {x, 2.4}), 0.02);
  }
}

TEST(SkillsSim, FlatKickFromOneMetreBehindLeavesOnItsLine) {
  const Vec2 target{3.0, 1.0};
  const Vec2 start = target.unit() * -1.0;
  const KickResult k = kick_from(start, target.angle() + 0.3, target);
  EXPECT_LT(k.off_line, 2 * kDeg);
  EXPECT_FALSE(k.touched_early);
  EXPECT_TRUE(k.kicked_state) << "skills/state says KICKED";
  EXPECT_NEAR(k.speed, 4.0, 0.1);
  // A pass that takes long to leave is read by the opponents: lined up on the way in and kicked
  // within 1.2 s of simulated time (stopping behind the ball first took 1.4 s).
  EXPECT_GT(k.kicked_after, 0.0);
  EXPECT_LT(k.kicked_after, 1.2) << k.kicked_after;
}

// The robot drives onto the ball as it kicks, and the simulator (like a real kicker) adds its
// velocity to the ball's: the kicker is asked that much less, so the ball leaves at the asked
// speed, never above the rules' 6.5 m/s (uncorrected: 5.6 + 0.8 m/s).
TEST(SkillsSim, AKickOnTheMoveLeavesAtTheAskedSpeedNeverAboveTheRules) {
  const Vec2 target{3.0, -1.0};
  const KickResult k = kick_from(target.unit() * -1.0, target.angle(), target, 8.0, {0, 0}, 5.6);
  ASSERT_GT(k.kicked_after, 0.0);
  EXPECT_NEAR(k.speed, 5.6, 0.15);
  EXPECT_LE(k.speed, model::rules::kMaxBallSpeed);
  EXPECT_LT(k.off_line, 2 * kDeg);
}

// The ER-Force simulator's robot: its bar 1.5 cm inside the hull's front, in a mouth that takes a
// ball only within about 1.4 cm of the bar's middle (a ball beside it meets the hull and is pushed,
// not kicked). From twelve places round the ball, towards three targets: every kick fires, on its
// line, without the ball pushed first.
TEST(SkillsSim, KicksFireOnABarSetBackInAMouth) {
  model::RobotParams mouth;
  mouth.center_to_dribbler = 0.0645;
  int kicked = 0, on_line = 0, pushed = 0;
  double slowest = 0;
  for (int i = 0; i < 12; ++i) {
    const Vec2 ball{0.5 * (i % 3) - 0.5, 0.4 * (i % 2)};
    const Vec2 start = ball + Vec2::polar(0.6 + 0.1 * (i % 4), 0.5 * i);
    const Vec2 target = Vec2{3.0, -1.5 + 1.5 * (i % 3)};
    SimLoop loop(0.0, mouth);
    loop.world().add_robot(sim::Team::Blue, 1, start, 0.3 * i);
    place_ball(loop.world(), ball);
    double at = -1, off = 1e9;
    bool early = false;
    loop.run(4.0, [&](skills::FrameCommands& f, double now) {
      auto in = intent(1, tiki_msg_INTENT_KICK, target.x, target.y, now);
      in.kick_kind = tiki_msg_KICK_FLAT;
      in.kick_speed = 4.0;
      f.set_intent(in);
    }, [&](const sim::World& w) {
      if (w.kicks() == 0 && model::distance(w.ball().pos, ball) > 0.01) early = true;
      if (w.kicks() > 0 && at < 0) at = w.time();
      if (at > 0 && w.time() > at + 0.02) {
        off = std::fabs(model::wrap_angle(w.ball().vel.angle() - (target - ball).angle()));
        return false;
      }
      return true;
    });
    kicked += at > 0 ? 1 : 0;
    on_line += off < 3 * kDeg ? 1 : 0;
    pushed += early ? 1 : 0;
    slowest = std::max(slowest, at);
  }
  std::printf("bar in a mouth: %d of 12 kicked, %d on their line, %d pushed first, the slowest after %.2f s\n",
              kicked, on_line, pushed, slowest);
  EXPECT_EQ(kicked, 12);
  EXPECT_EQ(on_line, 12);
  EXPECT_EQ(pushed, 0);
}

TEST(SkillsSim, KickFromInFrontGoesRoundWithoutTouchingTheBall) {
  const Vec2 target{-2.0, 2.0};
  const KickResult k = kick_from(target.unit() * 0.4, 0.0, target);
  EXPECT_LT(k.off_line, 2 * kDeg);
  EXPECT_FALSE(k.touched_early);
}

TEST(SkillsSim, ABallByTheirDefenseAreaIsShotAtTheGoal) {
  // Balls lying just before and beside their defense area (the robot may not come nearer it than
  // defense_margin): the kick still reaches each and it leaves on its line at the goal.
  for (const Vec2 ball : {Vec2{3.82, 0.34}, Vec2{3.85, -1.0}, Vec2{4.5, 2.3}}) {
    const Vec2 target{6.0, -0.6};
    const Vec2 start = ball - (target - ball).unit() * 0.6 + Vec2{0.0, 0.3};
    const KickResult k = kick_from(start, (target - ball).angle(), target, 4.0, ball);
    EXPECT_GT(k.kicked_after, 0.0) << ball.x << ", " << ball.y << ": kicked";
    EXPECT_LT(k.kicked_after, 1.5) << ball.x << ", " << ball.y;
    EXPECT_LT(k.off_line, 2 * kDeg) << ball.x << ", " << ball.y;
    EXPECT_FALSE(k.touched_early);
    std::printf("ball at (%.2f, %.2f): kicked after %.2f s, %.1f degrees off its line\n", ball.x, ball.y,
                k.kicked_after, k.off_line / kDeg);
  }
}

TEST(SkillsSim, ABallHeldAtTheFrontIsTurnedWithAndKicked) {
  // Just caught, facing the passer: the robot turns with the ball on its dribbler to a target
  // 120 degrees round and kicks (going round the ball took 1.2 s).
  const skills::Settings s;
  const double reach = s.robot.ball_at_dribbler(s.ball.radius);
  const Vec2 target = Vec2::polar(3.0, 2.1);
  const KickResult k = kick_from({-reach + 0.005, 0.0}, 0.0, target);
  EXPECT_LT(k.off_line, 2 * kDeg);
  EXPECT_TRUE(k.kicked_state);
  EXPECT_GT(k.kicked_after, 0.0);
  EXPECT_LT(k.kicked_after, 0.9) << k.kicked_after;
  std::printf("held ball turned 120 degrees and kicked after %.2f s\n", k.kicked_after);
}

TEST(SkillsSim, ARollingBallIsKickedAlongItsLine) {
  // A loose ball still rolling across the kick's line at 0.6 m/s (slower than a pass): the robot
  // lines up where the ball will be and the kick leaves on the line to the target.
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 1, {-1.0, -0.3}, 0.0);
  sim::Ball b;
  b.pos = {0.0, -0.5};
  b.vel = {0.0, 0.6};
  loop.world().set_ball(b);
  const Vec2 target{4.0, 1.0};
  double off = 1e9, rolling = 0;  // the ball's speed just before the kick
  std::uint64_t kicked_at = 0;
  loop.run(6.0, [&](skills::FrameCommands& f, double now) {
    auto in = intent(1, tiki_msg_INTENT_KICK, target.x, target.y, now);
    in.kick_kind = tiki_msg_KICK_FLAT;
    in.kick_speed = 4.0;
    f.set_intent(in);
  }, [&](const sim::World& w) {
    if (w.kicks() == 0) rolling = w.ball().vel.norm();
    if (w.kicks() > 0 && kicked_at == 0) kicked_at = w.steps();
    if (kicked_at > 0 && w.steps() == kicked_at + 2) {
      off = std::fabs(model::wrap_angle(w.ball().vel.angle() - (target - w.ball().pos).angle()));
      return false;
    }
    return true;
  });
  ASSERT_GT(kicked_at, 0u) << "kicked within 6 s";
  EXPECT_LT(off, 3 * kDeg);
  EXPECT_GT(rolling, 0.1) << "kicked while it still rolled (waiting for it to stop took 2 s)";
  EXPECT_LT(static_cast<double>(kicked_at) * loop.world().dt(), 1.5);
}

TEST(SkillsSim, AChipWithoutASpeedLandsWithinTenPercentOfItsDistance) {
  for (const double distance : {1.0, 2.0, 3.0}) {  // (a chip within the ball speed limit flies up to 3.2 m)
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 1, {-1.0, 0.3}, 0.0);
    place_ball(loop.world(), {0, 0});
    Vec2 kicked_from, landed;
    bool flew = false, down = false;
    loop.run(8.0, [&](skills::FrameCommands& f, double now) {
      auto in = intent(1, tiki_msg_INTENT_KICK, distance, 0.0, now);
      in.kick_kind = tiki_msg_KICK_CHIP;
      f.set_intent(in);
    }, [&](const sim::World& w) {
      if (w.ball().z > 0 && !flew) {
        flew = true;
        kicked_from = w.ball().pos;
      }
      if (w.ball().hops > 0 && !down) {  // the first landing's step
        down = true;
        landed = w.ball().pos;
      }
      return !down;
    });
    ASSERT_TRUE(flew) << distance;
    const double asked = model::distance(kicked_from, {distance, 0.0});
    const double flown = model::distance(kicked_from, landed);
    std::printf("chip asked %.2f m, landed after %.2f m (%+.1f%%), %.3f m beside the line\n", asked,
                flown, 100 * (flown / asked - 1), std::fabs(landed.y));
    EXPECT_NEAR(flown, asked, 0.1 * asked) << "within 10% of the asked distance";
  }
}

TEST(SkillsSim, KeeperGuardsOnTheBallGoalLineInsideOurArea) {
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 0, {-3.0, 2.0}, 0.0);
  place_ball(loop.world(), {-3.0, -2.0});
  loop.run(4.0, [](skills::FrameCommands& f, double now) {
    f.set_intent(intent(0, tiki_msg_INTENT_KEEP_GOAL, 0, 0, now));
  });
  const model::Field field = loop.world().config().field;
  const Vec2 p = loop.world().robots().front().pos;
  EXPECT_TRUE(field.our_defense_area().contains(p));
  const Vec2 g = field.our_goal(), b{-3.0, -2.0};
  EXPECT_LT(std::fabs((b - g).unit().cross(p - g)), 0.03) << "on the ball-goal line";
}

TEST(SkillsSim, PlacementEndsWithinTheRulesAndBacksOff) {
  // Pushed from behind, pulled back from against the touch-line wall, pulled out of the corner
  // behind our goal line (against the end wall), pulled away from our defense area (the way
  // behind the ball crosses it).
  const std::pair<Vec2, Vec2> cases[] = {{{1.0, 1.0}, {2.5, -1.0}}, {{1.0, 1.0}, {-1.5, 2.0}},
                                         {{-2.8, 4.72}, {-2.2, 3.3}}, {{5.0, -4.7}, {3.8, -3.2}},
                                         {{-6.28, -2.6}, {-5.8, -4.3}}, {{-4.14, -1.07}, {-3.2, -1.07}}};
  for (const auto& [ball, target] : cases) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 4, {-1.0, 0.0}, 0.0);
    place_ball(loop.world(), ball);
    double placed_at = -1;
    loop.run(15.0, [&](skills::FrameCommands& f, double now) {
      f.set_intent(intent(4, tiki_msg_INTENT_PLACE_BALL, target.x, target.y, now));
    }, [&](const sim::World& w) {
      const auto& r = w.robots().front();
      const double clear = model::distance(r.pos, w.ball().pos) - w.config().robot.radius -
                           w.config().ball.radius;
      const bool done = model::distance(w.ball().pos, target) < model::rules::kPlacementTolerance &&
                        w.ball().vel.norm() < 0.01 && clear > model::rules::kPlacementRobotDistance;
      if (done && placed_at < 0) placed_at = w.time();
      if (!done) placed_at = -1;
      return !(placed_at >= 0 && w.time() - placed_at > 0.5);  // held for half a second
    });
    EXPECT_GE(placed_at, 0.0) << "target " << target.x << ", " << target.y;
    EXPECT_LT(loop.world().time(), 15.0);
    EXPECT_EQ(state_of(loop, 4).phase, tiki_msg_SKILL_DONE);
    EXPECT_FALSE(state_of(loop, 4).simplified);
  }
}

TEST(SkillsSim, KeeperGoesToItsGoalLine) {
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 0, {-3.0, 1.0}, 0.0);
  place_ball(loop.world(), {-2.0, 0.0});
  const model::Field field = loop.world().config().field;
  const Vec2 spot{-field.half_length() + 0.045, 0.3};
  loop.run(5.0, [&](skills::FrameCommands& f, double now) {
    f.set_intent(intent(0, tiki_msg_INTENT_GO_TO, spot.x, spot.y, now));
  });
  EXPECT_LT(model::distance(loop.world().robots().front().pos, spot), 0.03);
}

TEST(SkillsSim, KeeperLeftInTheirAreaWhenTheHalvesSwitchComesHome) {
  // At half time the teams change sides: the keeper starts the second half deep in what is now
  // their defense area, a few centimetres from its goal line. It leaves into the field (never
  // behind their goal, where the nearest way out used to trap it) and reaches our area.
  SimLoop loop;
  const model::Field field = loop.world().config().field;
  loop.world().add_robot(sim::Team::Blue, 0, {field.half_length() - 0.1, -0.5}, 3.1);
  place_ball(loop.world(), {0.0, 0.0});
  double deepest = -1e9;
  loop.run(10.0, [&](skills::FrameCommands& f, double now) {
    f.set_intent(intent(0, tiki_msg_INTENT_KEEP_GOAL, 0, 0, now));
  }, [&](const sim::World& w) {
    deepest = std::max(deepest, w.robots().front().pos.x);
    return !field.our_defense_area().contains(w.robots().front().pos);
  });
  EXPECT_LT(deepest, field.half_length()) << "never behind their goal line";
  EXPECT_TRUE(field.our_defense_area().contains(loop.world().robots().front().pos));
}

// One pass to a striker in front of their goal, turned in one touch at `aim`; where the ball
// crossed their goal line (y; 1e9 when it did not), and its slowest speed between pass and kick.
struct OneTouch {
  double goal_y = 1e9;
  double slowest = 1e9;
  std::uint64_t kicks = 0;
};
OneTouch one_touch(Vec2 at, Vec2 from, Vec2 aim, double speed) {
  SimLoop loop;
  const model::Field field = loop.world().config().field;
  loop.world().add_robot(sim::Team::Blue, 2, at + Vec2{-0.2, 0.3}, 0.0);
  place_ball(loop.world(), from);
  OneTouch res;
  bool passed = false;
  loop.run(5.0, [&](skills::FrameCommands& f, double now) {
    if (!passed && loop.world().time() > 1.0) {  // the pass, once the striker had time to get there
      skills::testing::roll_ball(loop.world(), from, (at - from).unit() * speed);
      passed = true;
    }
    auto in = intent(2, tiki_msg_INTENT_RECEIVE, at.x, at.y, now);
    in.has_redirect = true;
    in.redirect_target.x = aim.x;
    in.redirect_target.y = aim.y;
    f.set_intent(in);
  }, [&](const sim::World& w) {
    if (passed && w.kicks() == 0) res.slowest = std::min(res.slowest, w.ball().vel.norm());
    if (w.ball().pos.x >= field.half_length()) {
      res.goal_y = w.ball().pos.y;
      return false;
    }
    return true;
  });
  res.kicks = loop.world().kicks();
  return res;
}

TEST(SkillsSim, OneTouchRedirectSendsAPassIntoTheGoal) {
  // A pass back from near their goal line, 55 degrees off the shot's line, into the striker's
  // front: the ball never stops at the striker's feet and crosses the goal line at the aim.
  const model::Field field = model::Field::division_a();
  const Vec2 aim{field.half_length(), 0.3};
  const OneTouch r = one_touch({4.0, -0.5}, {5.5, -1.5}, aim, 4.0);
  EXPECT_EQ(r.kicks, 1u);
  EXPECT_GT(r.slowest, 1.0) << "redirected on the run, not stopped first";
  EXPECT_LT(std::fabs(r.goal_y), field.goal_width / 2) << "between the posts";
  EXPECT_NEAR(r.goal_y, aim.y, 0.15);
}

TEST(SkillsSim, OneTouchFromAFortyFiveDegreePassScoresNineOfTen) {
  // Ten strikers across the front of an empty goal, each passed to at 4 m/s from 2.5-3 m, the
  // passer 45 degrees off the striker's line to its aim (either side, aims across the mouth).
  const model::Field field = model::Field::division_a();
  int goals = 0;
  for (int i = 0; i < 10; ++i) {
    const Vec2 at{3.0 + 0.25 * (i % 4), -1.2 + 0.27 * i};
    const Vec2 aim{field.half_length(), (i % 3 - 1) * 0.3};
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    const Vec2 from = at + (aim - at).unit().rotated(side * 45 * kDeg) * (2.5 + 0.05 * i);
    const OneTouch r = one_touch(at, from, aim, 4.0);
    const bool in = std::fabs(r.goal_y) < field.goal_width / 2;
    std::printf("one touch %d: at (%.2f, %.2f) from (%.2f, %.2f): %s (y %.2f, kicks %d)\n", i, at.x, at.y,
                from.x, from.y, in ? "goal" : "missed", r.goal_y, static_cast<int>(r.kicks));
    goals += in ? 1 : 0;
  }
  EXPECT_GE(goals, 9);
}

TEST(SkillsSim, OnlyTheKeeperGoesIntoOurDefenseAreaToKick) {
  const model::Field field = model::Field::division_a();
  const Vec2 ball{-5.3, 0.5};
  for (const int id : {3, 0}) {  // a field robot, then the referee's goalie
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, id, {-3.5, 0.5}, 3.1);
    place_ball(loop.world(), ball);
    double deepest = -1e9;  // m the body got into our area (> 0: inside)
    loop.run(6.0, [&](skills::FrameCommands& f, double now) {
      f.set_keeper(0);
      auto in = intent(id, tiki_msg_INTENT_KICK, -1.0, 3.0, now);
      in.kick_kind = tiki_msg_KICK_CHIP;
      f.set_intent(in);
    }, [&](const sim::World& w) {
      deepest = std::max(deepest, w.config().robot.radius - to_rect(w.robots().front().pos, field.our_defense_area()));
      return w.kicks() == 0;
    });
    if (id == 0) {
      EXPECT_EQ(loop.world().kicks(), 1) << "the keeper clears it";
    } else {
      EXPECT_EQ(loop.world().kicks(), 0);
      EXPECT_LT(deepest, 0.0) << "a field robot stays out";
    }
  }
}

TEST(SkillsSim, KeeperSavesStraightShotsFromFourMetres) {
  // Ten shots at 5 m/s from 4 m, from across the field's front of our goal, at points spread over
  // the goal mouth; the keeper waits on its guard spot until the kick.
  const model::Field field = model::Field::division_a();
  const Vec2 goal = field.our_goal();
  const double half_mouth = field.goal_width / 2 - 0.05;
  int saved = 0;
  for (int i = 0; i < 10; ++i) {
    const double a = (-50.0 + 100.0 * i / 9.0) * kDeg;
    const Vec2 from = goal + Vec2{std::cos(a), std::sin(a)} * 4.0;
    const Vec2 aim{goal.x, half_mouth * std::sin(2.3 * i + 0.4)};  // spread over the mouth, both sides
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 0, {goal.x + 0.5, 0.0}, 0.0);
    place_ball(loop.world(), from);
    auto keep = [](skills::FrameCommands& f, double now) {
      f.set_keeper(0);
      f.set_intent(intent(0, tiki_msg_INTENT_KEEP_GOAL, 0, 0, now));
    };
    loop.run(2.0, keep);  // on its guard spot, facing the ball
    sim::Ball shot;
    shot.pos = from;
    shot.vel = (aim - from).unit() * 5.0;
    shot.sliding = true;
    loop.world().set_ball(shot);
    bool scored = false;
    loop.run(2.0, keep, [&](const sim::World& w) {
      scored = scored || (w.ball().pos.x < goal.x && std::fabs(w.ball().pos.y) < field.goal_width / 2);
      return !scored;
    });
    if (!scored) ++saved;
    EXPECT_TRUE(field.our_defense_area().grown(0.1).contains(loop.world().robots().front().pos)) << "shot " << i;
  }
  EXPECT_GE(saved, 9) << "of 10";
  std::printf("saved %d of 10\n", saved);
}

TEST(SkillsSim, KeeperStopsASlowBallRollingIntoOurGoal) {
  // A 2.9 m/s ball deflected towards our goal from 3.5 m out, the keeper off to the other side
  // (a match's own goal).
  const model::Field field = model::Field::division_a();
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 0, {field.our_goal().x + 0.5, -0.6}, 0.0);
  sim::Ball b;
  b.pos = {-2.6, 0.95};
  b.vel = Vec2{-3.4, -0.3}.unit() * 2.9;
  loop.world().set_ball(b);
  bool scored = false;
  loop.run(3.0, [](skills::FrameCommands& f, double now) {
    f.set_keeper(0);
    f.set_intent(intent(0, tiki_msg_INTENT_KEEP_GOAL, 0, 0, now));
  }, [&](const sim::World& w) {
    scored = scored || w.ball().pos.x < field.our_goal().x;
    return !scored;
  });
  EXPECT_FALSE(scored);
  EXPECT_LT(loop.world().ball().vel.norm(), 0.5) << "held, not knocked on";
}
