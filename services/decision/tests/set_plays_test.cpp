// What a coach checks in every referee state, for both deciders: the distances to the ball, STOP's
// speed, kickoff and penalty positions, one kicker and the double touch, the placement and its
// lane, a robot sent off by a card, finite numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "scene.hpp"
#include "tiki/decision/baseline.hpp"
#include "tiki/decision/paper_play.hpp"
#include "tiki/decision/simple_play.hpp"

using namespace tiki;
using decision::testing::count;
using decision::testing::finite;
using decision::testing::kRobotRadius;
using decision::testing::of;
using decision::testing::Scene;
using decision::testing::target;
using model::Vec2;

namespace {

constexpr double kStopDistance = 0.5;  // m, the rules' (robot body to ball)
const model::Field kField = model::Field::division_a();

bool in_area(Vec2 p, const model::RectT<double>& r, double grow) { return r.grown(grow).contains(p); }

class SetPlays : public ::testing::TestWithParam<const char*> {
 protected:
  decision::Decider make() {
    decision::Settings s;
    const std::string kind = GetParam();
    return kind == "baseline" ? decision::baseline_decider(s)
           : kind == "paper"  ? decision::paper_decider(s, {}, {})
                              : decision::simple_decider(s);
  }
  // Every robot but `except` keeps the rules' distance to the ball in what it is told.
  static void keeps_off(const decision::Intents& v, Vec2 ball, int except = -1) {
    for (const auto& i : v) {
      if (i.robot_id == except || i.kind == tiki_msg_INTENT_STOP) continue;
      if (i.kind == tiki_msg_INTENT_KEEP_GOAL) {  // on the ball-goal line, far from the ball here
        EXPECT_EQ(i.robot_id, 0);
        continue;
      }
      EXPECT_EQ(i.kind, tiki_msg_INTENT_GO_TO) << "robot " << int(i.robot_id);
      EXPECT_TRUE(i.avoid_ball) << "robot " << int(i.robot_id);
      EXPECT_GE(i.keep_off_radius, kStopDistance) << "robot " << int(i.robot_id);
      EXPECT_GE(model::distance(target(i), ball) - kRobotRadius, kStopDistance) << "robot " << int(i.robot_id);
    }
  }
};

}  // namespace

TEST_P(SetPlays, HaltAndTimeoutsStopEveryone) {
  Scene sc;
  auto d = make();
  for (auto cmd : {tiki_msg_CMD_HALT, tiki_msg_CMD_OUR_TIMEOUT, tiki_msg_CMD_THEIR_TIMEOUT}) {
    sc.command(cmd);
    const auto v = sc.decide(d);
    EXPECT_EQ(v.size(), 6u);
    EXPECT_EQ(count(v, tiki_msg_INTENT_STOP), 6);
  }
}

TEST_P(SetPlays, StopKeepsHalfAMetreAtWalkingSpeedOutOfTheDefenseAreas) {
  for (const Vec2 ball : {Vec2{1.0, 0.5}, Vec2{-3.9, 0.3}, Vec2{3.8, -1.0}, Vec2{0.62, 0.3},
                          Vec2{-5.3, 0.2}}) {  // the last next to our keeper
    Scene sc(ball);
    auto d = make();
    const auto v = sc.decide(d);
    ASSERT_EQ(v.size(), 6u);
    keeps_off(v, ball);
    for (const auto& i : v) {
      EXPECT_GT(i.max_speed, 0.0);
      EXPECT_LE(i.max_speed, 1.5);
      if (i.robot_id == 0) continue;  // the keeper
      EXPECT_FALSE(in_area(target(i), kField.our_defense_area(), kRobotRadius)) << int(i.robot_id);
      EXPECT_FALSE(in_area(target(i), kField.their_defense_area(), kRobotRadius + 0.2)) << int(i.robot_id);
    }
  }
}

TEST_P(SetPlays, StopKeepsHalfAMetreFromABallOutAtTheWall) {
  // The ball just went out: over a touch line against the wall, into a corner, behind a goal
  // line; robots stand round it where they chased it. None is told to a spot within half a metre
  // (the floor ends at the wall: a spot pushed off the ball into the wall comes back).
  for (const Vec2 ball : {Vec2{0.8, -4.72}, Vec2{-2.5, 4.75}, Vec2{6.2, 4.7}, Vec2{-6.25, -2.3}}) {
    Scene sc(ball);
    for (std::size_t i = 1; i < 6; ++i) {
      const double a = 1.3 * static_cast<double>(i);
      sc.world->ours._buffer[i].pos = {ball.x + 0.25 * std::cos(a), ball.y + 0.25 * std::sin(a)};
    }
    auto d = make();
    const auto v = sc.decide(d);
    keeps_off(v, ball);
  }
}

TEST_P(SetPlays, TheirFreeKickKeepsHalfAMetreAndWallsTheGoal) {
  Scene sc({-2.0, 1.0});
  auto d = make();
  sc.command(tiki_msg_CMD_THEIR_DIRECT_FREE);
  const auto v = sc.decide(d);
  keeps_off(v, sc.ball());
  // One robot stands on the line from the ball to our goal.
  int walls = 0;
  for (const auto& i : v) {
    if (i.kind == tiki_msg_INTENT_GO_TO && model::distance_to_segment(target(i), sc.ball(), kField.our_goal()) < 0.05) ++walls;
  }
  EXPECT_GE(walls, 1);
}

TEST_P(SetPlays, TheirCornerFreeKickAtTheWallGlancesIntoTheField) {
  // The ball 0.2 m from our touch line and goal line: a shot at our goal meets the wall. Met
  // square on, the wall's round body would send it straight back over the touch line (and give
  // them the same free kick again); met off centre, it sends it along the field.
  Scene sc({-5.8, -4.3});
  auto d = make();
  sc.command(tiki_msg_CMD_THEIR_DIRECT_FREE);
  const auto v = sc.decide(d);
  keeps_off(v, sc.ball());
  const double reach = kRobotRadius + 0.0215;  // robot centre to ball centre at contact
  const Vec2 in = (kField.our_goal() - sc.ball()).unit();  // the shot's way
  const tiki_msg_RobotIntent* wall = nullptr;
  double along = 0;
  for (const auto& i : v) {
    const Vec2 c = target(i);
    const double s = (c - sc.ball()).dot(in), off = std::fabs(in.cross(c - sc.ball()));
    if (i.kind == tiki_msg_INTENT_GO_TO && s > 0 && off < reach && (wall == nullptr || s < along)) {
      wall = &i;  // the first the shot meets
      along = s;
    }
  }
  ASSERT_NE(wall, nullptr) << "the shot at our goal meets a robot";
  const Vec2 c = target(*wall);
  const double off = in.cross(c - sc.ball());
  const Vec2 contact = sc.ball() + in * (along - std::sqrt(reach * reach - off * off));  // ball centre
  const Vec2 n = (contact - c).unit();
  const Vec2 out = in - n * (2 * in.dot(n));
  EXPECT_GT(out.y, -0.05) << "not back over the touch line";
  EXPECT_GT(out.x, 0.5) << "along the field";
}

TEST_P(SetPlays, OurFreeKickOneKickerThatLeavesTheBallAfterIt) {
  Scene sc({2.0, -1.0});
  auto d = make();
  sc.command(tiki_msg_CMD_OUR_DIRECT_FREE);
  sc.ref.current_action_time_remaining = 5.0;
  auto v = sc.decide(d);
  ASSERT_EQ(count(v, tiki_msg_INTENT_KICK), 1);
  int kicker = -1;
  for (const auto& i : v) {
    if (i.kind == tiki_msg_INTENT_KICK) kicker = i.robot_id;
  }
  EXPECT_NE(kicker, 0) << "not the keeper";
  EXPECT_EQ(of(v, kicker).kick_not_before, 0.0) << "at once: within the rules' time";
  keeps_off(v, sc.ball(), kicker);
  // The ball was kicked: the kicker must not touch it again before another robot did.
  sc.set_ball({2.6, -1.0});
  sc.world->ball.last_touched_by = static_cast<std::int16_t>(kicker);
  v = sc.decide(d);
  EXPECT_EQ(d.game().phase, decision::Phase::Running);
  const auto& k = of(v, kicker);
  EXPECT_EQ(k.kind, tiki_msg_INTENT_GO_TO);
  EXPECT_TRUE(k.avoid_ball);
  EXPECT_GE(model::distance(target(k), sc.ball()), 0.5);
  // Another robot plays the ball (kicks it, or keeps it: the paper's play with nothing open).
  EXPECT_EQ(count(v, tiki_msg_INTENT_KICK) + count(v, tiki_msg_INTENT_DRIBBLE_TO), 1)
      << "another robot goes for the ball";
  // Once an opponent touched it, the kicker may play it again.
  sc.world->ball.last_touched_by = -2;
  sc.decide(d);
  EXPECT_EQ(d.game().no_touch, -1);
}

TEST_P(SetPlays, KickoffPositions) {
  for (const bool ours : {true, false}) {
    Scene sc({0, 0});
    auto d = make();
    sc.command(ours ? tiki_msg_CMD_OUR_KICKOFF_PREPARE : tiki_msg_CMD_THEIR_KICKOFF_PREPARE);
    for (int step = 0; step < 2; ++step) {
      const auto v = sc.decide(d);
      int kicker = -1;
      for (const auto& i : v) {
        const Vec2 t = target(i);
        if (ours && (i.kind == tiki_msg_INTENT_KICK || (i.kind == tiki_msg_INTENT_GO_TO && t.norm() < 0.5))) {
          EXPECT_EQ(kicker, -1) << "one kicker";
          kicker = i.robot_id;
          if (i.kind == tiki_msg_INTENT_GO_TO) {
            EXPECT_LT(t.x, 0.0) << "the kicker waits behind the ball";
          }
          continue;
        }
        if (i.kind != tiki_msg_INTENT_GO_TO) continue;
        EXPECT_LE(t.x, -kRobotRadius) << "our half, robot " << int(i.robot_id);
        EXPECT_GE(t.norm(), 0.5 + kRobotRadius) << "out of the centre circle, robot " << int(i.robot_id);
      }
      if (ours) {
        EXPECT_NE(kicker, -1);
        if (step == 1) {
          EXPECT_EQ(of(v, kicker).kind, tiki_msg_INTENT_KICK) << "after NORMAL_START";
        }
      } else {
        keeps_off(v, sc.ball());
      }
      sc.command(tiki_msg_CMD_NORMAL_START);
    }
  }
}

TEST_P(SetPlays, PenaltyPositions) {
  const double hl = kField.half_length();
  {  // ours: at their goal
    Scene sc({hl - 3.0, 0});  // the ball in front of their defense area
    auto d = make();
    sc.command(tiki_msg_CMD_OUR_PENALTY_PREPARE);
    auto v = sc.decide(d);
    int kicker = -1;
    for (const auto& i : v) {
      if (i.robot_id == 0) continue;
      if (model::distance(target(i), sc.ball()) < 0.5) {
        kicker = i.robot_id;
        EXPECT_LT(target(i).x, sc.ball().x) << "behind the ball";
        continue;
      }
      EXPECT_LE(target(i).x + kRobotRadius, sc.ball().x - 1.0) << "robot " << int(i.robot_id);
    }
    ASSERT_NE(kicker, -1);
    sc.command(tiki_msg_CMD_NORMAL_START);
    v = sc.decide(d);
    EXPECT_EQ(of(v, kicker).kind, tiki_msg_INTENT_KICK);
    EXPECT_GT(of(v, kicker).target.x, hl - 0.01) << "at the goal";
  }
  {  // theirs: at our goal
    Scene sc({-hl + 3.0, 0.2});
    auto d = make();
    sc.command(tiki_msg_CMD_THEIR_PENALTY_PREPARE);
    const auto v = sc.decide(d);
    const auto& k = of(v, 0);
    EXPECT_EQ(k.kind, tiki_msg_INTENT_GO_TO);
    EXPECT_LT(std::fabs(k.target.x + hl), kRobotRadius) << "the keeper touches the goal line";
    EXPECT_LT(std::fabs(k.target.y), kField.goal_width / 2);
    for (const auto& i : v) {
      if (i.robot_id == 0) continue;
      EXPECT_GE(target(i).x - kRobotRadius, sc.ball().x + 1.0) << "robot " << int(i.robot_id);
    }
  }
}

TEST_P(SetPlays, OurPlacementPlacesAtTheDesignatedPointInOurFrame) {
  Scene sc({1.0, 0.5});
  sc.world->flipped = true;  // we defend +x: league coordinates are turned round
  auto d = make();
  sc.command(tiki_msg_CMD_OUR_BALL_PLACEMENT);
  sc.ref.has_designated_position = true;
  sc.ref.designated_position = {-2.0, 1.0};  // league: ours is (2, -1)
  const auto v = sc.decide(d);
  ASSERT_EQ(count(v, tiki_msg_INTENT_PLACE_BALL), 1);
  for (const auto& i : v) {
    if (i.kind != tiki_msg_INTENT_PLACE_BALL) continue;
    EXPECT_EQ(i.robot_id, 4) << "the robot nearest the ball";
    EXPECT_DOUBLE_EQ(i.target.x, 2.0);
    EXPECT_DOUBLE_EQ(i.target.y, -1.0);
  }
  keeps_off(v, sc.ball(), 4);
  // A force start follows: once placed, the placer keeps 0.5 m too.
  sc.ref.next_command = tiki_msg_CMD_FORCE_START;
  sc.set_ball({2.05, -1.0});
  const auto placed = sc.decide(d);
  EXPECT_EQ(of(placed, 4).kind, tiki_msg_INTENT_GO_TO);
  EXPECT_GE(model::distance(target(of(placed, 4)), sc.ball()) - kRobotRadius, 0.5);
}

TEST_P(SetPlays, TheirPlacementKeepsClearOfTheBallToTargetLine) {
  Scene sc({-1.5, 0.0});
  auto d = make();
  sc.command(tiki_msg_CMD_THEIR_BALL_PLACEMENT);
  sc.ref.has_designated_position = true;
  sc.ref.designated_position = {-3.5, -2.0};  // the lane crosses where robots 1 and 2 stand
  const auto v = sc.decide(d);
  const Vec2 t{-3.5, -2.0};
  for (const auto& i : v) {
    if (i.kind != tiki_msg_INTENT_GO_TO) continue;
    EXPECT_GE(model::distance_to_segment(target(i), sc.ball(), t) - kRobotRadius, 0.5) << int(i.robot_id);
  }
  keeps_off(v, sc.ball());
}

TEST_P(SetPlays, TheirPlacementAlongOurGoalLineSendsEveryoneIntoTheField) {
  // The ball went out behind our goal; they carry it along the goal line to the corner. The side of
  // the lane away from it lies off the floor: every robot of ours, the keeper too, leaves the lane
  // into the field (as the game controller sees it: robots on the goal line, 4 fouls in 2 s).
  Scene sc({-6.15, 1.5});
  auto d = make();
  sc.command(tiki_msg_CMD_THEIR_BALL_PLACEMENT);
  sc.ref.has_designated_position = true;
  sc.ref.designated_position = {-5.8, -4.3};
  const Vec2 t{-5.8, -4.3};
  const Vec2 on_line[] = {{-5.9, 0.5}, {-6.1, 2.0}, {-6.1, -2.2}, {-6.1, -3.0}};
  for (auto& r : view_mut(sc.world->ours)) {
    if (r.id < static_cast<int>(std::size(on_line))) r.pos = {on_line[r.id].x, on_line[r.id].y};
  }
  const auto v = sc.decide(d);
  ASSERT_EQ(v.size(), 6u);
  const auto floor = kField.playing_area().grown(kField.boundary);
  for (const auto& i : v) {
    ASSERT_EQ(i.kind, tiki_msg_INTENT_GO_TO) << int(i.robot_id);
    EXPECT_GE(model::distance_to_segment(target(i), sc.ball(), t) - kRobotRadius, 0.5) << int(i.robot_id);
    EXPECT_TRUE(floor.grown(-kRobotRadius).contains(target(i))) << int(i.robot_id);
  }
}

TEST_P(SetPlays, AYellowCardSendsARobotOffByTheHalfwayLine) {
  for (auto cmd : {tiki_msg_CMD_STOP, tiki_msg_CMD_FORCE_START, tiki_msg_CMD_THEIR_DIRECT_FREE}) {
    Scene sc;
    sc.ref.ours.max_allowed_bots = 5;
    auto d = make();
    sc.command(cmd);
    const auto v = sc.decide(d);
    ASSERT_EQ(v.size(), 6u);
    int off = 0;
    for (const auto& i : v) {
      const Vec2 t = target(i);
      if (i.kind == tiki_msg_INTENT_GO_TO && std::fabs(t.y) - kRobotRadius > kField.half_width()) {
        ++off;
        EXPECT_NE(i.robot_id, 0) << "the keeper stays";
        EXPECT_LT(std::fabs(t.x), 1.0) << "by the halfway line";
      }
    }
    EXPECT_EQ(off, 1);
  }
}

TEST_P(SetPlays, ARobotSentOffWaitsClearOfTheBallAndThePlacementLane) {
  // The ball went out by the halfway line, on the side the robot leaves by; they place it.
  Scene sc({-0.4, 4.6});
  sc.ref.ours.max_allowed_bots = 5;
  auto d = make();
  sc.command(tiki_msg_CMD_THEIR_BALL_PLACEMENT);
  sc.ref.has_designated_position = true;
  sc.ref.designated_position = {-1.2, 4.3};
  const Vec2 t{-1.2, 4.3};
  for (auto& r : view_mut(sc.world->ours)) {
    if (r.id == 3) r.pos = {-0.5, 3.0};  // the one nearest the exit
  }
  int off = 0;
  for (const auto& i : sc.decide(d)) {
    if (i.kind != tiki_msg_INTENT_GO_TO || std::fabs(target(i).y) - kRobotRadius <= kField.half_width()) continue;
    ++off;
    EXPECT_GE(model::distance_to_segment(target(i), sc.ball(), t) - kRobotRadius, 0.5) << int(i.robot_id);
    EXPECT_GE(model::distance(target(i), sc.ball()) - kRobotRadius, 0.5) << int(i.robot_id);
  }
  EXPECT_EQ(off, 1);
}

TEST_P(SetPlays, TheRobotSentOffKeepsGoingWhenAnotherComesNearerTheExit) {
  Scene sc;
  sc.ref.ours.max_allowed_bots = 5;
  auto d = make();
  sc.command(tiki_msg_CMD_STOP);
  auto off_robot = [](const decision::Intents& v) {
    for (const auto& i : v) {
      if (i.kind == tiki_msg_INTENT_GO_TO && std::fabs(target(i).y) - kRobotRadius > kField.half_width()) return int(i.robot_id);
    }
    return -1;
  };
  const int first = off_robot(sc.decide(d));
  ASSERT_GE(first, 1);
  // Another of ours walks right up to the exit (as a placing robot carrying the ball there would).
  for (auto& r : view_mut(sc.world->ours)) {
    if (r.id != first && r.id != 0) {
      r.pos = {0.0, kField.half_width() - 0.1};
      break;
    }
  }
  EXPECT_EQ(off_robot(sc.decide(d)), first);
}

TEST_P(SetPlays, IntentsAreFiniteInEveryState) {
  tiki_msg_PassCandidate pass{};
  pass.receive_point = {std::nan(""), 1.0};
  pass.kick_speed = std::numeric_limits<double>::infinity();
  for (int c = tiki_msg_CMD_HALT; c <= tiki_msg_CMD_UNKNOWN; ++c) {
    for (const Vec2 ball : {Vec2{0, 0}, Vec2{-5.9, 0.1}, Vec2{5.9, -4.4}}) {
      Scene sc(ball);
      auto d = make();
      sc.command(static_cast<tiki_msg_GameCommand>(c));
      sc.ref.has_designated_position = true;
      sc.ref.designated_position = {1.0, 1.0};
      for (int step = 0; step < 2; ++step) {
        for (const auto& i : sc.decide(d, &pass)) EXPECT_TRUE(finite(i)) << "command " << c;
        sc.command(tiki_msg_CMD_NORMAL_START);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothDeciders, SetPlays, ::testing::Values("simple", "baseline", "paper"));
