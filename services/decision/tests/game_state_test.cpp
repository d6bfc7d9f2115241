// The referee's command read into a phase: set pieces end when the ball moved 0.05 m from where
// it lay when the command came (the game controller keeps the command), a NORMAL_START means
// what came before it, the kicker of our set piece may not touch the ball again, the designated
// position comes into our frame.
#include <gtest/gtest.h>

#include "scene.hpp"
#include "tiki/decision/game_state.hpp"

using namespace tiki;
using decision::Phase;
using decision::testing::Scene;

namespace {

Phase phase(decision::GameTracker& t, Scene& sc) { return t.update(*sc.world, &sc.ref, false).phase; }

}  // namespace

TEST(GameState, CommandsGivePhases) {
  Scene sc;
  decision::GameTracker t;
  const std::pair<tiki_msg_GameCommand, Phase> cases[] = {
      {tiki_msg_CMD_HALT, Phase::Halted},
      {tiki_msg_CMD_STOP, Phase::Stopped},
      {tiki_msg_CMD_FORCE_START, Phase::Running},
      {tiki_msg_CMD_OUR_KICKOFF_PREPARE, Phase::OurKickoffPrepare},
      {tiki_msg_CMD_THEIR_KICKOFF_PREPARE, Phase::TheirKickoffPrepare},
      {tiki_msg_CMD_OUR_PENALTY_PREPARE, Phase::OurPenaltyPrepare},
      {tiki_msg_CMD_THEIR_PENALTY_PREPARE, Phase::TheirPenaltyPrepare},
      {tiki_msg_CMD_OUR_DIRECT_FREE, Phase::OurFreeKick},
      {tiki_msg_CMD_THEIR_INDIRECT_FREE, Phase::TheirFreeKick},
      {tiki_msg_CMD_OUR_TIMEOUT, Phase::OurTimeout},
      {tiki_msg_CMD_THEIR_TIMEOUT, Phase::TheirTimeout},
      {tiki_msg_CMD_OUR_BALL_PLACEMENT, Phase::OurPlacement},
      {tiki_msg_CMD_THEIR_BALL_PLACEMENT, Phase::TheirPlacement},
  };
  for (const auto& [cmd, want] : cases) {
    sc.command(cmd);
    EXPECT_EQ(phase(t, sc), want) << decision::name(want);
  }
  EXPECT_EQ(t.update(*sc.world, nullptr, false).phase, Phase::Halted) << "no referee: halted";
  EXPECT_EQ(t.update(*sc.world, nullptr, true).phase, Phase::Running) << "asked to play without one";
}

TEST(GameState, KickoffLastsUntilTheBallMovedFiveCentimetres) {
  Scene sc({0, 0});
  decision::GameTracker t;
  sc.command(tiki_msg_CMD_OUR_KICKOFF_PREPARE);
  EXPECT_EQ(phase(t, sc), Phase::OurKickoffPrepare);
  sc.command(tiki_msg_CMD_NORMAL_START);
  EXPECT_EQ(phase(t, sc), Phase::OurKickoff);
  t.set_kicker(4);
  sc.set_ball({0.04, 0});
  EXPECT_EQ(phase(t, sc), Phase::OurKickoff) << "4 cm: not yet in play";
  sc.set_ball({0.06, 0});
  const auto g = t.update(*sc.world, &sc.ref, false);
  EXPECT_EQ(g.phase, Phase::Running);
  EXPECT_EQ(g.no_touch, 4) << "the kicker may not touch it again (the world model knew no toucher)";
  sc.set_ball({0.0, 0});
  EXPECT_EQ(phase(t, sc), Phase::Running) << "in play stays in play while the command is kept";
}

TEST(GameState, TheirKickoffAndPenaltyFollowTheirPrepare) {
  Scene sc({0, 0});
  decision::GameTracker t;
  sc.command(tiki_msg_CMD_THEIR_KICKOFF_PREPARE);
  phase(t, sc);
  sc.command(tiki_msg_CMD_NORMAL_START);
  EXPECT_EQ(phase(t, sc), Phase::TheirKickoff);
  sc.command(tiki_msg_CMD_THEIR_PENALTY_PREPARE);
  phase(t, sc);
  sc.command(tiki_msg_CMD_NORMAL_START);
  EXPECT_EQ(phase(t, sc), Phase::TheirPenalty);
  sc.command(tiki_msg_CMD_STOP);
  phase(t, sc);
  sc.command(tiki_msg_CMD_NORMAL_START);
  EXPECT_EQ(phase(t, sc), Phase::Running) << "a NORMAL_START after STOP is running play";
}

TEST(GameState, FreeKickKickerBannedUntilAnotherRobotTouches) {
  Scene sc({2.0, 1.0});
  decision::GameTracker t;
  sc.command(tiki_msg_CMD_OUR_DIRECT_FREE);
  EXPECT_EQ(phase(t, sc), Phase::OurFreeKick);
  sc.set_ball({2.5, 1.0});
  sc.world->ball.last_touched_by = 3;
  auto g = t.update(*sc.world, &sc.ref, false);
  EXPECT_EQ(g.phase, Phase::Running);
  EXPECT_EQ(g.no_touch, 3);
  sc.world->ball.last_touched_by = -100;  // unknown: still banned
  EXPECT_EQ(t.update(*sc.world, &sc.ref, false).no_touch, 3);
  sc.world->ball.last_touched_by = -2;  // their robot 1
  EXPECT_EQ(t.update(*sc.world, &sc.ref, false).no_touch, -1);
  // Their free kick bans nobody of ours.
  sc.command(tiki_msg_CMD_THEIR_DIRECT_FREE);
  phase(t, sc);
  sc.set_ball({1.0, 1.0});
  sc.world->ball.last_touched_by = -1;
  g = t.update(*sc.world, &sc.ref, false);
  EXPECT_EQ(g.phase, Phase::Running);
  EXPECT_EQ(g.no_touch, -1);
}

TEST(GameState, DesignatedPositionInOurFrameAndAllowedRobots) {
  Scene sc;
  decision::GameTracker t;
  sc.command(tiki_msg_CMD_OUR_BALL_PLACEMENT);
  sc.ref.has_designated_position = true;
  sc.ref.designated_position = {2.0, -1.5};  // league coordinates
  sc.ref.ours.max_allowed_bots = 5;
  sc.ref.next_command = tiki_msg_CMD_FORCE_START;
  auto g = t.update(*sc.world, &sc.ref, false);
  EXPECT_TRUE(g.has_target);
  EXPECT_DOUBLE_EQ(g.target.x, 2.0);
  EXPECT_DOUBLE_EQ(g.target.y, -1.5);
  EXPECT_EQ(g.max_robots, 5u);
  EXPECT_TRUE(g.force_start_next);
  sc.world->flipped = true;  // we defend +x in the league's frame: the world is turned round
  g = t.update(*sc.world, &sc.ref, false);
  EXPECT_DOUBLE_EQ(g.target.x, -2.0);
  EXPECT_DOUBLE_EQ(g.target.y, 1.5);
}
