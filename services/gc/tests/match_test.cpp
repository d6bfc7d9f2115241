// The game controller's match: its command sequence, goals, balls out, stages and summary.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "match_rig.hpp"
#include "tiki/gc/truth.hpp"

using namespace tiki;
using namespace tiki::gc;
using namespace tiki::gc::test;


TEST(Match, StartsWithHaltThenStopThenKickoffThenNormalStart) {
  Rig rig;
  auto p = rig.packet();
  EXPECT_EQ(p.source_identifier(), "tiki-gc");
  EXPECT_EQ(p.stage(), R::NORMAL_FIRST_HALF_PRE);
  EXPECT_EQ(p.command(), R::HALT);
  EXPECT_EQ(p.command_counter(), 0u);
  EXPECT_EQ(p.next_command(), R::STOP);
  EXPECT_EQ(p.blue().name(), "tiki blue");
  EXPECT_EQ(p.yellow().name(), "tiki yellow");
  EXPECT_EQ(p.blue().goalkeeper(), 0u);
  EXPECT_EQ(p.blue().max_allowed_bots(), 11u);
  EXPECT_EQ(p.yellow().timeouts(), 4u);
  EXPECT_FALSE(p.blue_team_on_positive_half());
  EXPECT_EQ(p.packet_timestamp(), 1000000000u);
  ASSERT_TRUE(p.IsInitialized());  // every required field set

  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  ASSERT_EQ(rig.changes.size(), 4u);
  const R::Command expected[] = {R::HALT, R::STOP, R::PREPARE_KICKOFF_BLUE, R::NORMAL_START};
  const double at[] = {0, 1, 4, 6};  // halt_s, + stop_s, + kickoff_delay_s
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(rig.changes[k].command, expected[k]) << k;
    EXPECT_EQ(rig.changes[k].counter, k) << k;
    EXPECT_NEAR(rig.changes[k].t, at[k], 0.011) << k;
  }
  // The ball was put on the centre for the kickoff, at the STOP.
  ASSERT_EQ(rig.teleports.size(), 1u);
  EXPECT_NEAR(rig.teleports[0].t, 1, 0.011);
  EXPECT_EQ(rig.teleports[0].pos.x, 0);
  EXPECT_EQ(rig.teleports[0].pos.y, 0);

  // The half runs from the kickoff's NORMAL_START.
  p = rig.packet();
  EXPECT_EQ(p.stage(), R::NORMAL_FIRST_HALF);
  EXPECT_NEAR(static_cast<double>(p.stage_time_left()), 60e6, 1e4);
  EXPECT_FALSE(p.has_next_command());
  EXPECT_NEAR(static_cast<double>(p.command_timestamp()), (Rig::kStart + 6) * 1e6, 1.1e4);
  rig.run_for(5);
  EXPECT_NEAR(static_cast<double>(rig.packet().stage_time_left()), 55e6, 1e4);
  EXPECT_GE(rig.packets_at_once, 4);
}

TEST(Match, YellowMayKickOffFirst) {
  Settings s = Rig::fast();
  s.first_kickoff = Team::Yellow;
  Rig rig(s);
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  EXPECT_EQ(rig.changes[2].command, R::PREPARE_KICKOFF_YELLOW);
}

// A shot into the goal at +x: a goal for the team attacking +x, STOP, the ball back on the centre and
// a kickoff for the other team.
void shoot_into_positive_goal(bool blue_on_positive_half) {
  Settings s = Rig::fast();
  s.blue_on_positive_half = blue_on_positive_half;
  Rig rig(s);
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  const Team attacker = blue_on_positive_half ? Team::Yellow : Team::Blue;
  const Team defender = other(attacker);
  const auto kickoff_for_defender =
      defender == Team::Blue ? R::PREPARE_KICKOFF_BLUE : R::PREPARE_KICKOFF_YELLOW;

  rig.truth.ball = {4.5, 0.2};
  rig.kick(attacker, 3, {1, 0.1}, 4.0);
  const std::size_t teleports = rig.teleports.size();
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  auto p = rig.packet();
  EXPECT_EQ(rig.match.score(attacker), 1u);
  EXPECT_EQ(rig.match.score(defender), 0u);
  EXPECT_EQ((attacker == Team::Blue ? p.blue() : p.yellow()).score(), 1u);
  EXPECT_EQ((attacker == Team::Blue ? p.yellow() : p.blue()).score(), 0u);
  EXPECT_EQ(p.next_command(), kickoff_for_defender);
  // Counted when the whole ball was over the line, between the posts.
  EXPECT_GT(rig.seen_ball.x, 6.0 + 0.0215);
  ASSERT_EQ(p.game_events_size(), 1);
  const auto& goal = p.game_events(0);
  EXPECT_EQ(goal.type(), ssl::GameEvent::GOAL);
  EXPECT_EQ(goal.goal().by_team(), attacker == Team::Blue ? ssl::BLUE : ssl::YELLOW);
  EXPECT_EQ(goal.goal().kicking_bot(), 3u);
  EXPECT_NEAR(goal.goal().location().x(), 6.0, 1e-4);
  EXPECT_NEAR(goal.goal().location().y(), 0.35, 1e-4);  // 1.5 m at a slope of 0.1 from y = 0.2
  EXPECT_NEAR(goal.goal().kick_location().x(), 4.5, 0.05);

  ASSERT_EQ(rig.teleports.size(), teleports + 1);
  EXPECT_EQ(rig.teleports.back().pos.x, 0);
  EXPECT_EQ(rig.teleports.back().pos.y, 0);

  const double t_goal = rig.elapsed();
  ASSERT_TRUE(rig.until_command(kickoff_for_defender, 5));
  EXPECT_NEAR(rig.elapsed() - t_goal, 3, 0.011);
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 5));
  EXPECT_NEAR(rig.elapsed() - t_goal, 5, 0.011);
  EXPECT_EQ(rig.match.stage(), R::NORMAL_FIRST_HALF);
  EXPECT_EQ(rig.match.summary(rig.t)["goals"], 1);
}

TEST(Match, GoalAtPositiveXCountsForBlueWhenBlueAttacksPositiveX) { shoot_into_positive_goal(false); }
TEST(Match, GoalAtPositiveXCountsForYellowWhenYellowAttacksPositiveX) { shoot_into_positive_goal(true); }

TEST(Match, GoalAtNegativeXAndOwnGoalsCountForTheAttacker) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {-5, 0};
  rig.kick(Team::Blue, 1, {-1, 0}, 3.0);  // blue defends -x: an own goal
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  EXPECT_EQ(rig.match.score(Team::Yellow), 1u);
  EXPECT_EQ(rig.match.next_command(), R::PREPARE_KICKOFF_BLUE);
}

TEST(Match, BallOverTheCrossbarIsOutOverTheGoalLine) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {5.5, 0};
  rig.truth.ball_z = 0.2;
  rig.kick(Team::Blue, 2, {1, 0}, 3.0);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  EXPECT_EQ(rig.match.score(Team::Blue), 0u);
  EXPECT_EQ(events_of(rig, ssl::GameEvent::BALL_LEFT_FIELD_GOAL_LINE).size(), 1u);
}

TEST(Match, BallOverTheTouchLineGivesStopPlacementAtTheCrossingAndAFreeKickForTheOtherTeam) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  // Yellow 1 pushed it last; it leaves over the +y touch line at x = 1.2 (from (1, 4.4) along (2, 1)).
  rig.truth.ball = {1.0, 4.4};
  rig.truth.ball_vel = {2.0, 1.0};
  rig.touch(Team::Yellow, 1);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  EXPECT_GT(rig.seen_ball.y, 4.5 + 0.0215);  // the whole ball was out
  auto p = rig.packet();
  ASSERT_EQ(p.game_events_size(), 1);
  const auto& out = p.game_events(0);
  EXPECT_EQ(out.type(), ssl::GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  EXPECT_EQ(out.ball_left_field_touch_line().by_team(), ssl::YELLOW);
  EXPECT_EQ(out.ball_left_field_touch_line().by_bot(), 1u);
  EXPECT_NEAR(out.ball_left_field_touch_line().location().x(), 1.2, 1e-4);
  EXPECT_NEAR(out.ball_left_field_touch_line().location().y(), 4.5, 1e-4);
  EXPECT_EQ(p.next_command(), R::DIRECT_FREE_BLUE);
  // Placed 0.2 m inside the touch line at the crossing: designated (mm) and teleported (m).
  ASSERT_TRUE(p.has_designated_position());
  EXPECT_NEAR(p.designated_position().x(), 1200.0F, 0.1F);
  EXPECT_NEAR(p.designated_position().y(), 4300.0F, 0.1F);
  EXPECT_NEAR(rig.teleports.back().pos.x, 1.2, 1e-6);
  EXPECT_NEAR(rig.teleports.back().pos.y, 4.3, 1e-9);
  EXPECT_NEAR(rig.teleports.back().t, rig.elapsed(), 1e-9);

  const double t_out = rig.elapsed();
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_BLUE, 5));
  EXPECT_NEAR(rig.elapsed() - t_out, 3, 0.011);
  EXPECT_TRUE(rig.packet().has_designated_position());
  EXPECT_FALSE(rig.match.running());  // not before the ball moved
  // Taken: the ball moves, the spot is no longer sent.
  rig.kick(Team::Blue, 1, {-1, -1}, 2.0);
  ASSERT_TRUE(rig.run_until([&] { return !rig.packet().has_designated_position(); }, 1));
  EXPECT_TRUE(rig.match.running());
  EXPECT_EQ(rig.match.command(), R::DIRECT_FREE_BLUE);  // the command stays, as the league's does
}

TEST(Match, BallOutNearTheCornerIsPlacedInsideBothLines) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {5.95, -4.0};
  rig.truth.ball_vel = {0.1, -3.0};
  rig.touch(Team::Blue, 4);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  EXPECT_NEAR(rig.teleports.back().pos.x, 5.8, 1e-9);
  EXPECT_NEAR(rig.teleports.back().pos.y, -4.3, 1e-9);
  EXPECT_EQ(rig.match.next_command(), R::DIRECT_FREE_YELLOW);
}

TEST(Match, BallOverTheGoalLineByTheAttackersIsAGoalKickOneMetreOutByTheDefendersACorner) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {5.5, 2.0};
  rig.kick(Team::Blue, 2, {1, 0}, 2.0);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  EXPECT_EQ(rig.match.score(Team::Blue), 0u);
  const auto out = events_of(rig, ssl::GameEvent::BALL_LEFT_FIELD_GOAL_LINE);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].ball_left_field_goal_line().by_team(), ssl::BLUE);
  EXPECT_NEAR(out[0].ball_left_field_goal_line().location().y(), 2.0, 1e-4);
  EXPECT_NEAR(rig.teleports.back().pos.x, 5.0, 1e-9);  // a goal kick for yellow
  EXPECT_NEAR(rig.teleports.back().pos.y, 4.3, 1e-9);
  EXPECT_EQ(rig.match.next_command(), R::DIRECT_FREE_YELLOW);
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_YELLOW, 5));
  // Yellow plays it out over its own goal line: a corner for blue.
  rig.kick(Team::Yellow, 1, {1, -0.5}, 3.0);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  EXPECT_NEAR(rig.teleports.back().pos.x, 5.8, 1e-9);
  EXPECT_NEAR(rig.teleports.back().pos.y, 4.3, 1e-9);
  EXPECT_EQ(rig.match.next_command(), R::DIRECT_FREE_BLUE);
}

TEST(Match, ATeleportTheSimulatorMissedIsSentAgainBeforeTheRestart) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.apply_teleports = false;
  rig.truth.ball = {1.0, 4.4};
  rig.truth.ball_vel = {0, 1.0};
  rig.touch(Team::Yellow, 1);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  rig.truth.ball_vel = {};
  const std::size_t sent = rig.teleports.size();
  const double t_out = rig.elapsed();
  // The ball stays out: after stop_s the teleport goes again, every 0.5 s; the second one lands.
  ASSERT_TRUE(rig.run_until([&] { return rig.teleports.size() == sent + 1; }, 4));
  EXPECT_NEAR(rig.elapsed() - t_out, 3, 0.011);
  EXPECT_EQ(rig.match.command(), R::STOP);
  rig.apply_teleports = true;
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_BLUE, 2));
  EXPECT_EQ(rig.teleports.size(), sent + 2);
  EXPECT_NEAR(rig.elapsed() - t_out, 4, 0.011);

  // One that never lands: the restart goes ahead after placement_attempts re-sends.
  rig.apply_teleports = false;
  rig.truth.ball_vel = {0, -3.0};
  rig.touch(Team::Blue, 2);
  ASSERT_TRUE(rig.until_command(R::STOP, 4));
  rig.truth.ball_vel = {};
  const std::size_t sent2 = rig.teleports.size();
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_YELLOW, 10));
  EXPECT_EQ(rig.teleports.size(), sent2 + 5);
  // The ball never came back into the field: it cannot leave it again.
  rig.run_for(1);
  EXPECT_EQ(rig.match.command(), R::DIRECT_FREE_YELLOW);
}

TEST(Match, RobotsTooFastInStopRaiseOneEventEachAfterTheGracePeriod) {
  Settings s = Rig::fast();
  s.stop_s = 5;
  Rig rig(s);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  rig.truth.robots[1].vel = {2.0, 0};     // blue 1: too fast
  rig.truth.robots[3].vel = {0, -1.4};    // yellow 1: within the limit
  rig.run_for(1.9);                       // the grace period
  EXPECT_TRUE(events_of(rig, ssl::GameEvent::BOT_TOO_FAST_IN_STOP).empty());
  rig.run_for(0.2);
  auto fast = events_of(rig, ssl::GameEvent::BOT_TOO_FAST_IN_STOP);
  ASSERT_EQ(fast.size(), 1u);
  EXPECT_EQ(fast[0].bot_too_fast_in_stop().by_team(), ssl::BLUE);
  EXPECT_EQ(fast[0].bot_too_fast_in_stop().by_bot(), 1u);
  EXPECT_NEAR(fast[0].bot_too_fast_in_stop().speed(), 2.0F, 1e-5F);
  rig.run_for(1.0);  // still too fast: no second event in this STOP
  EXPECT_EQ(events_of(rig, ssl::GameEvent::BOT_TOO_FAST_IN_STOP).size(), 1u);
  rig.truth.robots[3].vel = {0, -1.6};  // yellow 1 too
  rig.run_for(0.1);
  fast = events_of(rig, ssl::GameEvent::BOT_TOO_FAST_IN_STOP);
  ASSERT_EQ(fast.size(), 2u);
  EXPECT_EQ(fast[1].bot_too_fast_in_stop().by_team(), ssl::YELLOW);
  // Not in running play.
  for (auto& r : rig.truth.robots) r.vel = {};
  rig.truth.robots[1].pos = {-1, 1};  // back in its half for the kickoff
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 10));
  rig.truth.robots[1].vel = {3.0, 0};
  rig.run_for(3);
  EXPECT_EQ(rig.match.event_counts().at("BOT_TOO_FAST_IN_STOP"), 2u);
}

TEST(Match, AKickAbove6p5MetresPerSecondRaisesAnEvent) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {0, 0};
  rig.kick(Team::Yellow, 2, {0, 1}, 6.0);
  rig.run_for(0.1);
  EXPECT_TRUE(events_of(rig, ssl::GameEvent::BOT_KICKED_BALL_TOO_FAST).empty());
  rig.truth.ball = {0, 0};
  rig.kick(Team::Yellow, 2, {0, 1}, 7.0);
  rig.run_for(0.05);
  const auto fast = events_of(rig, ssl::GameEvent::BOT_KICKED_BALL_TOO_FAST);
  ASSERT_EQ(fast.size(), 1u);
  EXPECT_EQ(fast[0].bot_kicked_ball_too_fast().by_team(), ssl::YELLOW);
  EXPECT_EQ(fast[0].bot_kicked_ball_too_fast().by_bot(), 2u);
  EXPECT_NEAR(fast[0].bot_kicked_ball_too_fast().initial_ball_speed(), 7.0F, 1e-5F);
  EXPECT_FALSE(fast[0].bot_kicked_ball_too_fast().chipped());
  // A foul that stops the game: a free kick for blue where the kick was taken.
  EXPECT_EQ(rig.match.command(), R::STOP);
  EXPECT_EQ(rig.match.next_command(), R::DIRECT_FREE_BLUE);
  EXPECT_EQ(rig.match.foul_counter(Team::Yellow), 1u);
  EXPECT_NEAR(rig.teleports.back().pos.x, 0, 0.1);
  EXPECT_NEAR(rig.teleports.back().pos.y, 0, 0.1);
}

TEST(Match, HalfEndsSidesSwitchAndTheOtherTeamKicksOffTheSecondHalf) {
  Settings s = Rig::fast();
  s.half_s = 20;
  Rig rig(s);
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  const double t_kickoff = rig.elapsed();
  ASSERT_TRUE(rig.run_until([&] { return rig.match.stage() == R::NORMAL_HALF_TIME; }, 25));
  EXPECT_NEAR(rig.elapsed() - t_kickoff, 20, 0.011);
  auto p = rig.packet();
  EXPECT_EQ(p.command(), R::HALT);
  EXPECT_TRUE(p.blue_team_on_positive_half());
  EXPECT_NEAR(static_cast<double>(p.stage_time_left()), 10e6, 1e4);

  ASSERT_TRUE(rig.run_until([&] { return rig.match.stage() == R::NORMAL_SECOND_HALF_PRE; }, 11));
  EXPECT_NEAR(rig.elapsed() - t_kickoff, 30, 0.011);
  for (auto& r : rig.truth.robots) r.pos.x = -r.pos.x;  // the teams changed ends
  const std::size_t before = rig.changes.size();
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 10));
  ASSERT_EQ(rig.changes.size(), before + 3);
  EXPECT_EQ(rig.changes[before].command, R::STOP);
  EXPECT_EQ(rig.changes[before + 1].command, R::PREPARE_KICKOFF_YELLOW);
  EXPECT_EQ(rig.match.stage(), R::NORMAL_SECOND_HALF);
  EXPECT_TRUE(rig.packet().blue_team_on_positive_half());

  // Blue now defends +x: a goal there is yellow's.
  rig.truth.ball = {5, 0};
  rig.kick(Team::Yellow, 1, {1, 0}, 3.0);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  EXPECT_EQ(rig.match.score(Team::Yellow), 1u);
  EXPECT_EQ(rig.match.next_command(), R::PREPARE_KICKOFF_BLUE);

  // 20 s of game time: the clock stood still in the 3 s of STOP after the goal.
  const double t_second = rig.changes[before + 2].t;
  ASSERT_TRUE(rig.run_until([&] { return rig.match.stage() == R::POST_GAME; }, 25));
  EXPECT_NEAR(rig.elapsed() - t_second, 23, 0.011);
  EXPECT_EQ(rig.match.command(), R::HALT);
  rig.run_for(5);
  EXPECT_EQ(rig.match.stage(), R::POST_GAME);
  EXPECT_EQ(rig.match.summary(rig.t)["stage"], "POST_GAME");
}

TEST(Match, SummaryCountsShotsPassesTriedAndCompletedAndPossession) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  // Blue 1 passes to blue 2 (completed); blue 2 passes, yellow 3 intercepts (tried); yellow 3 passes
  // to yellow 5 (completed); yellow 5 shoots at blue's goal (-x).
  rig.truth.ball = {0, 0};
  rig.kick(Team::Blue, 1, {0, 1}, 2.0);
  rig.run_for(1.0);
  rig.truth.ball_vel = {};
  rig.touch(Team::Blue, 2);
  rig.run_for(1.0);
  rig.kick(Team::Blue, 2, {0.3, -1}, 2.0);
  rig.run_for(0.5);
  rig.truth.ball_vel = {};
  rig.touch(Team::Yellow, 3);
  rig.run_for(1.0);
  rig.kick(Team::Yellow, 3, {0, 1}, 2.0);
  rig.run_for(0.5);
  rig.truth.ball_vel = {};
  rig.touch(Team::Yellow, 5);
  rig.run_for(1.0);
  rig.truth.ball = {-3, 0};
  rig.kick(Team::Yellow, 5, {-1, 0.05}, 1.0);
  rig.run_for(0.5);

  const auto j = rig.match.summary(rig.t);
  EXPECT_EQ(j["kicks"], 4);
  EXPECT_EQ(j["shots"], 1);
  EXPECT_EQ(j["passes"], 2);
  EXPECT_EQ(j["passes_tried"], 3);
  EXPECT_EQ(j["teams"]["blue"]["passes_tried"], 2);
  EXPECT_EQ(j["teams"]["blue"]["passes_completed"], 1);
  EXPECT_EQ(j["teams"]["yellow"]["passes_completed"], 1);
  EXPECT_EQ(j["teams"]["yellow"]["shots"], 1);
  EXPECT_EQ(j["goals"], 0);
  // Every instant of play went to one team: the two rates add up to the share of play.
  const double in_play = j["in_play_s"].get<double>(), match_s = j["match_s"].get<double>();
  EXPECT_GT(in_play, 5.0);
  EXPECT_NEAR(j["possession"]["blue"].get<double>() + j["possession"]["yellow"].get<double>(),
              in_play / match_s, 0.01);
  EXPECT_NEAR(j["run_time_s"].get<double>(), rig.elapsed(), 1e-9);
  EXPECT_NEAR(j["sim_time_s"].get<double>(), rig.elapsed() - 0.01, 1e-6);
  EXPECT_EQ(j["source"], "tiki-gc");
}

TEST(Match, RejectsSettingsItCannotRunWith) {
  Settings s;
  s.half_s = 0;
  EXPECT_THROW(Match(s, 0), std::invalid_argument);
  s = Settings{};
  s.first_kickoff = Team::Unknown;
  EXPECT_THROW(Match(s, 0), std::invalid_argument);
  s = Settings{};
  s.prepare_timeout_s = 1;  // shorter than the least preparation
  EXPECT_THROW(Match(s, 0), std::invalid_argument);
}

TEST(Truth, FromTheDdsSampleAndNonFiniteNumbersRefused) {
  tiki_msg_SimTruth m{};
  tiki_msg_TruthRobot robots[2]{};
  robots[0].team = tiki_msg_TEAM_BLUE;
  robots[0].id = 3;
  robots[0].pos = {1, 2};
  robots[0].vel = {0.5, 0};
  robots[1].team = tiki_msg_TEAM_YELLOW;
  robots[1].id = 7;
  m.robots._buffer = robots;
  m.robots._length = m.robots._maximum = 2;
  m.ball.pos = {0.5, -0.5};
  m.kicks = 4;
  m.last_kick_team = tiki_msg_TEAM_YELLOW;
  m.last_kick_id = 7;
  m.last_kick_speed = 3;
  m.last_touch_team = tiki_msg_TEAM_UNKNOWN;
  auto t = truth_from(m);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->robots.size(), 2u);
  EXPECT_EQ(t->robots[0].team, Team::Blue);
  EXPECT_EQ(t->robots[0].id, 3);
  EXPECT_EQ(t->robots[0].pos.y, 2);
  EXPECT_EQ(t->robots[1].team, Team::Yellow);
  EXPECT_EQ(t->ball.x, 0.5);
  EXPECT_EQ(t->kicks, 4u);
  EXPECT_EQ(t->last_kick_team, Team::Yellow);
  EXPECT_EQ(t->last_kick_id, 7);
  EXPECT_EQ(t->last_touch_id, -1);

  std::string why;
  m.ball.vel.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(truth_from(m, &why));
  EXPECT_NE(why.find("ball"), std::string::npos);
  m.ball.vel.x = 0;
  robots[1].pos.x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(truth_from(m, &why));
  EXPECT_NE(why.find("robot 7"), std::string::npos);
}
