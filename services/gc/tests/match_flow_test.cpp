// The game's flow as the league's game controller runs it: set pieces not taken in time, ball
// placement by the teams, no progress, goals from free kicks, cards and penalties.
#include <gtest/gtest.h>

#include "match_rig.hpp"

using namespace tiki;
using namespace tiki::gc;
using namespace tiki::gc::test;
using E = ssl::GameEvent;

namespace {

// A ball out over the +y touch line at x = 1.2 by yellow 1: blue's free kick at (1.2, 4.3).
void ball_out_by_yellow(Rig& rig) {
  rig.truth.ball = {1.0, 4.4};
  rig.truth.ball_vel = {2.0, 1.0};
  rig.touch(Team::Yellow, 1);
  ASSERT_TRUE(rig.until_command(R::STOP, 2));
  rig.truth.ball_vel = {};
}

// Yellow 1 rams the blue keeper three times (4 m/s, apart again in between): three fouls.
void three_crashes(Rig& rig) {
  for (int k = 0; k < 3; ++k) {
    rig.truth.robots[3].pos = {-5.0, 0};
    rig.truth.robots[3].vel = {-4.0, 0};
    rig.run_until([&] { return rig.truth.robots[3].pos.x < -5.5; }, 1);
    rig.truth.robots[3].vel = {};
    rig.run_for(0.1);
  }
}

Settings placing() {
  Settings s = Rig::fast();
  s.blue_can_place = s.yellow_can_place = true;
  return s;
}

}  // namespace

TEST(MatchFlow, AFreeKickNotTakenInFiveSecondsGoesOnWithAForceStart) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  ball_out_by_yellow(rig);
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_BLUE, 5));
  const double t_free = rig.elapsed();
  EXPECT_GT(rig.packet().current_action_time_remaining(), 4.9e6);
  ASSERT_TRUE(rig.until_command(R::FORCE_START, 6));
  EXPECT_NEAR(rig.elapsed() - t_free, 5.0, 0.011);
  EXPECT_EQ(events_of(rig, E::NO_PROGRESS_IN_GAME).size(), 1u);
  EXPECT_TRUE(rig.match.running());
}

TEST(MatchFlow, AKickoffNotTakenGoesOnWithAForceStartToo) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  const double t0 = rig.elapsed();
  ASSERT_TRUE(rig.until_command(R::FORCE_START, 6));
  EXPECT_NEAR(rig.elapsed() - t0, 5.0, 0.011);
}

TEST(MatchFlow, ThePlacingTeamSucceedsWithin15CentimetresThenTakesTheFreeKick) {
  Rig rig(placing());
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  const std::size_t teleports = rig.teleports.size();
  ball_out_by_yellow(rig);
  EXPECT_EQ(rig.match.next_command(), R::BALL_PLACEMENT_BLUE);
  EXPECT_EQ(rig.teleports.size(), teleports);  // the team places, not the rig
  ASSERT_TRUE(rig.until_command(R::BALL_PLACEMENT_BLUE, 4));
  auto p = rig.packet();
  EXPECT_EQ(p.next_command(), R::DIRECT_FREE_BLUE);
  EXPECT_NEAR(p.designated_position().x(), 1200.0F, 0.1F);
  EXPECT_NEAR(p.designated_position().y(), 4300.0F, 0.1F);
  EXPECT_TRUE(p.blue().can_place_ball());
  // Blue's placer carries it there (0.14 m short) and backs off.
  rig.truth.robots[1].pos = {1.2, 4.04};
  rig.truth.ball = {1.2, 4.3 - 0.14};
  rig.run_for(0.5);
  EXPECT_EQ(rig.match.command(), R::BALL_PLACEMENT_BLUE);  // the placer is still at the ball
  rig.truth.robots[1].pos = {0.5, 3.5};
  rig.step();
  EXPECT_EQ(rig.match.command(), R::STOP);
  const auto done = events_of(rig, E::PLACEMENT_SUCCEEDED);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_NEAR(done[0].placement_succeeded().precision(), 0.14F, 1e-3F);
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_BLUE, 3));
}

TEST(MatchFlow, APlacementBeyond15CentimetresFailsAndTheOtherTeamPlacesForItsFreeKick) {
  Rig rig(placing());
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  ball_out_by_yellow(rig);
  ASSERT_TRUE(rig.until_command(R::BALL_PLACEMENT_BLUE, 4));
  const double t_place = rig.elapsed();
  rig.truth.ball = {1.2, 4.3 - 0.16};
  ASSERT_TRUE(rig.until_command(R::BALL_PLACEMENT_YELLOW, 31));
  EXPECT_NEAR(rig.elapsed() - t_place, 30, 0.011);
  EXPECT_EQ(rig.match.event_counts().at("PLACEMENT_FAILED"), 1u);
  EXPECT_EQ(rig.packet().blue().ball_placement_failures(), 1u);
  EXPECT_EQ(rig.match.next_command(), R::DIRECT_FREE_YELLOW);
  // Yellow fails too: the rig places the ball and yellow takes the free kick.
  ASSERT_TRUE(rig.until_command(R::STOP, 31));
  EXPECT_EQ(rig.match.event_counts().at("PLACEMENT_FAILED"), 2u);
  EXPECT_NEAR(rig.teleports.back().pos.x, 1.2, 1e-9);
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_YELLOW, 3));
}

TEST(MatchFlow, AGoalAfterADirectFreeKickIsAFreeKickGoalAndAfterATouchByTheOthersIsNot) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  ball_out_by_yellow(rig);
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_BLUE, 5));
  rig.truth.ball = {1.2, 4.3};
  rig.kick(Team::Blue, 1, {4.8, -4.3}, 6.0);  // straight into yellow's goal at +x
  ASSERT_TRUE(rig.until_command(R::STOP, 3));
  EXPECT_EQ(rig.match.stats().team(Team::Blue).goals_free_kick, 1u);
  EXPECT_EQ(rig.match.summary(rig.t)["teams"]["blue"]["goals_by"]["free_kick"], 1);

  // The next free kick: a yellow robot touches the ball on its way in, so it is a goal of play.
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 10));
  ball_out_by_yellow(rig);
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_BLUE, 5));
  rig.truth.ball = {1.2, 4.3};
  rig.kick(Team::Blue, 1, {4.8, -4.3}, 6.0);
  rig.run_for(0.3);
  rig.touch(Team::Yellow, 1);
  ASSERT_TRUE(rig.until_command(R::STOP, 3));
  EXPECT_EQ(rig.match.stats().team(Team::Blue).goals_regular, 1u);
  EXPECT_EQ(rig.match.score(Team::Blue), 2u);
}

TEST(MatchFlow, NoProgressInPlayForFiveSecondsGivesAForceStartAfterAStop) {
  Settings s = Rig::fast();
  s.no_progress_s = 5;
  Rig rig(s);
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {2, 1};
  rig.kick(Team::Blue, 1, {0, 1}, 0.5);  // in play; it rolls a little and stops
  rig.run_for(0.2);
  rig.truth.ball_vel = {};
  const double t_rest = rig.elapsed();
  ASSERT_TRUE(rig.until_command(R::STOP, 6));
  EXPECT_NEAR(rig.elapsed() - t_rest, 5.0, 0.1);  // from its last 5 cm of way
  EXPECT_EQ(events_of(rig, E::NO_PROGRESS_IN_GAME).size(), 1u);
  EXPECT_EQ(rig.match.next_command(), R::FORCE_START);
  ASSERT_TRUE(rig.until_command(R::FORCE_START, 4));
}

TEST(MatchFlow, EveryThirdFoulIsAYellowCardAndARobotTooManyIsAFoulAfterTenSeconds) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {0, 2};
  rig.kick(Team::Blue, 1, {0, 1}, 0.5);
  three_crashes(rig);
  EXPECT_EQ(rig.match.event_counts().at("BOT_CRASH_UNIQUE"), 3u);
  EXPECT_EQ(rig.match.event_counts().at("MULTIPLE_FOULS"), 1u);
  auto p = rig.packet();
  EXPECT_EQ(p.yellow().foul_counter(), 3u);
  EXPECT_EQ(p.yellow().yellow_cards(), 1u);
  EXPECT_EQ(p.yellow().max_allowed_bots(), 10u);
  ASSERT_EQ(p.yellow().yellow_card_times_size(), 1);
  EXPECT_NEAR(p.yellow().yellow_card_times(0), 120e6, 0.5e6);
  EXPECT_EQ(rig.match.stats().team(Team::Yellow).yellow_cards, 1u);

  // With one robot allowed, two on the field for more than ten seconds is a foul.
  Settings s = Rig::fast();
  s.max_allowed_bots = 2;
  Rig few(s);
  ASSERT_TRUE(few.until_command(R::NORMAL_START, 20));
  few.truth.ball = {0, 2};
  few.kick(Team::Blue, 1, {0, 1}, 0.5);
  three_crashes(few);
  EXPECT_EQ(few.match.allowed_bots(Team::Yellow), 1);
  few.truth.robots[3].pos = {-3, 0};  // out of blue's defense area
  few.run_for(9.5);
  EXPECT_EQ(few.match.event_counts().count("TOO_MANY_ROBOTS"), 0u);
  few.run_for(1.0);
  EXPECT_EQ(few.match.event_counts().at("TOO_MANY_ROBOTS"), 1u);
  EXPECT_EQ(few.match.foul_counter(Team::Yellow), 4u);
}

TEST(MatchFlow, ADefenderTouchingInItsAreaGivesAPenaltyFromTheMarkWithTenSecondsToScore) {
  Rig rig;
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {4.5, 0.5};  // in yellow's area (yellow defends +x)
  rig.kick(Team::Blue, 1, {1, 0}, 0.3);
  rig.run_for(0.1);
  rig.truth.ball_vel = {};
  rig.truth.robots[3].pos = {4.6, 0.5};
  rig.truth.robots[3].ball_contact = true;  // yellow 1, not its keeper
  rig.step();
  rig.truth.robots[3].ball_contact = false;
  EXPECT_EQ(rig.match.command(), R::STOP);
  EXPECT_EQ(rig.match.next_command(), R::PREPARE_PENALTY_BLUE);
  EXPECT_EQ(events_of(rig, E::DEFENDER_IN_DEFENSE_AREA).size(), 1u);
  // The ball on the mark 8 m from yellow's goal; the others 1 m behind it, the keeper on its line.
  EXPECT_NEAR(rig.teleports.back().pos.x, 6.0 - 8.0, 1e-9);
  rig.truth.robots[0].pos = {-5.7, 0};    // blue keeper
  rig.truth.robots[1].pos = {-2.3, 0};    // the kicker
  rig.truth.robots[2].pos = {5.95, 0};    // yellow keeper
  rig.truth.robots[3].pos = {-3.5, 2};    // 1.5 m behind
  ASSERT_TRUE(rig.until_command(R::PREPARE_PENALTY_BLUE, 4));
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 3));
  rig.kick(Team::Blue, 1, {1, 0.3}, 0.5);
  const double t_start = rig.elapsed();
  ASSERT_TRUE(rig.until_command(R::STOP, 11));
  EXPECT_NEAR(rig.elapsed() - t_start, 10, 0.03);
  EXPECT_EQ(events_of(rig, E::PENALTY_KICK_FAILED).size(), 1u);
  EXPECT_EQ(rig.match.next_command(), R::DIRECT_FREE_YELLOW);
}

TEST(MatchFlow, ABallKeptInADefenseAreaIsAFreeKickTheRigPlacesOutsideTheArea) {
  Rig rig(placing());
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.truth.ball = {-5.2, 0.3};  // in blue's area, at rest
  rig.kick(Team::Blue, 0, {0, 1}, 0.01);
  rig.truth.ball_vel = {};
  ASSERT_TRUE(rig.until_command(R::STOP, 6));
  EXPECT_EQ(events_of(rig, E::KEEPER_HELD_BALL).size(), 1u);
  // Yellow's free kick 1 m from blue's area; nobody may place from inside it: the rig does.
  const std::size_t teleports = rig.teleports.size();
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_YELLOW, 5));
  ASSERT_EQ(rig.teleports.size(), teleports + 1);
  EXPECT_NEAR(rig.teleports.back().pos.x, -6.0 + 1.8 + 1.0, 1e-9);
}

TEST(MatchFlow, ATimeoutBeginsAtTheNextStoppageStopsTheClockAndTheRestartFollows) {
  Settings s = Rig::fast();
  s.timeout_length_s = 20;
  Rig rig(s);
  ASSERT_TRUE(rig.until_command(R::NORMAL_START, 20));
  rig.match.request_timeout(Team::Yellow);
  rig.run_for(1);
  EXPECT_EQ(rig.match.command(), R::NORMAL_START);  // not while the ball is in play
  const double left = rig.match.stage_time_left();
  ball_out_by_yellow(rig);
  ASSERT_TRUE(rig.until_command(R::TIMEOUT_YELLOW, 4));
  EXPECT_EQ(rig.packet().yellow().timeouts(), 3u);
  const double t0 = rig.elapsed();
  ASSERT_TRUE(rig.until_command(R::HALT, 21));
  EXPECT_NEAR(rig.elapsed() - t0, 20, 0.011);
  EXPECT_NEAR(rig.packet().yellow().timeout_time(), 280e6, 1e5);
  ASSERT_TRUE(rig.until_command(R::DIRECT_FREE_BLUE, 6));
  EXPECT_NEAR(rig.match.stage_time_left(), left, 0.2);  // the clock stood through it all
}
