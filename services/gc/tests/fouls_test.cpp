// The auto-referee's fouls on built ground truth: each in its situation, and not in a near miss.
#include <gtest/gtest.h>

#include <vector>

#include "tiki/gc/fouls.hpp"

using namespace tiki;
using namespace tiki::gc;
using R = ssl::Referee;
using E = ssl::GameEvent;
using model::Vec2;

namespace {

// Blue defends -x (its defense area x in [-6, -4.2], |y| <= 1.8), yellow +x; both keepers are 0.
struct Scene {
  AutoRef ref{FoulSettings{}};
  Truth truth;
  Situation g;
  double t = 0;
  std::vector<Foul> seen;

  Scene() {
    g.command = R::FORCE_START;
    g.in_play = true;
    g.since_command_s = 10;
  }
  TruthRobot& add(Team team, int id, Vec2 pos, Vec2 vel = {}) {
    truth.robots.push_back({team, id, pos, vel, false});
    return truth.robots.back();
  }
  TruthRobot& bot(Team team, int id) {
    for (auto& r : truth.robots) {
      if (r.team == team && r.id == id) return r;
    }
    throw std::runtime_error("no such robot");
  }
  // One 10 ms step: robots and ball move by their velocities, the referee looks.
  void step(int n = 1) {
    for (int k = 0; k < n; ++k) {
      t += 0.01;
      g.since_command_s += 0.01;
      truth.t_sim = t;
      truth.ball += truth.ball_vel * 0.01;
      for (auto& r : truth.robots) r.pos += r.vel * 0.01;
      for (auto& f : ref.check(truth, g, t)) seen.push_back(std::move(f));
    }
  }
  std::vector<Foul> of(E::Type type) const {
    std::vector<Foul> out;
    for (const auto& f : seen) {
      if (f.event.type() == type) out.push_back(f);
    }
    return out;
  }
};

TEST(Fouls, HeadOnCrashIsTheFasterRobotsFoulAndALegalTackleIsNone) {
  Scene s;
  s.add(Team::Blue, 1, {0, 0}, {2.5, 0});
  s.add(Team::Yellow, 2, {0.4, 0}, {-0.5, 0});  // closing at 3 m/s
  s.step(20);
  auto crash = s.of(E::BOT_CRASH_UNIQUE);
  ASSERT_EQ(crash.size(), 1u);
  EXPECT_EQ(crash[0].offender, Team::Blue);
  EXPECT_EQ(crash[0].event.bot_crash_unique().violator(), 1u);
  EXPECT_EQ(crash[0].event.bot_crash_unique().victim(), 2u);
  EXPECT_NEAR(crash[0].event.bot_crash_unique().crash_speed(), 3.0F, 1e-3F);
  EXPECT_FALSE(crash[0].stops);

  // A tackle: closing at 1.2 m/s, below the rules' 1.5.
  Scene tackle;
  tackle.add(Team::Blue, 1, {0, 0}, {1.0, 0});
  tackle.add(Team::Yellow, 2, {0.4, 0}, {-0.2, 0});
  tackle.step(30);
  EXPECT_TRUE(tackle.of(E::BOT_CRASH_UNIQUE).empty());
  EXPECT_TRUE(tackle.of(E::BOT_CRASH_DRAWN).empty());
  // Side by side at speed: no closing speed along the line between them.
  Scene abreast;
  abreast.add(Team::Blue, 1, {0, 0}, {3.0, 0});
  abreast.add(Team::Yellow, 2, {0, 0.185}, {3.0, 0});
  abreast.step(30);
  EXPECT_TRUE(abreast.of(E::BOT_CRASH_UNIQUE).empty());
}

TEST(Fouls, TwoRobotsAsFastAsEachOtherCrashDrawn) {
  Scene s;
  s.add(Team::Blue, 1, {0, 0}, {1.0, 0});
  s.add(Team::Yellow, 2, {0.4, 0}, {-1.1, 0});
  s.step(20);
  auto crash = s.of(E::BOT_CRASH_DRAWN);
  ASSERT_EQ(crash.size(), 1u);
  EXPECT_EQ(crash[0].offender, Team::Unknown);  // both
  EXPECT_EQ(crash[0].event.bot_crash_drawn().bot_blue(), 1u);
  EXPECT_TRUE(s.of(E::BOT_CRASH_UNIQUE).empty());
}

TEST(Fouls, PushingAnOpponentFurtherThan20CentimetresButNotLess) {
  // In contact, blue drives yellow back along +x.
  Scene s;
  s.add(Team::Blue, 1, {0, 0}, {0.5, 0});
  s.add(Team::Yellow, 2, {0.181, 0}, {0.5, 0});
  s.step(30);  // 0.15 m
  EXPECT_TRUE(s.of(E::BOT_PUSHED_BOT).empty());
  s.step(20);  // 0.25 m
  auto push = s.of(E::BOT_PUSHED_BOT);
  ASSERT_EQ(push.size(), 1u);
  EXPECT_EQ(push[0].offender, Team::Blue);
  EXPECT_EQ(push[0].event.bot_pushed_bot().victim(), 2u);
  EXPECT_GE(push[0].event.bot_pushed_bot().pushed_distance(), 0.2F);
}

TEST(Fouls, AttackerTouchingTheBallInTheOpponentsDefenseArea) {
  Scene s;
  s.truth.ball = {4.3, 0};  // yellow's area begins at x = 4.2
  auto& r = s.add(Team::Blue, 3, {4.12, 0});  // its body overlaps the area by 1 cm
  r.ball_contact = true;
  s.step();
  auto in = s.of(E::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_TRUE(in[0].stops);
  EXPECT_EQ(in[0].sanction, Sanction::FreeKick);
  EXPECT_EQ(in[0].offender, Team::Blue);
  // A near miss: 2 cm outside.
  Scene miss;
  miss.truth.ball = {4.2, 0};
  auto& m = miss.add(Team::Blue, 3, {4.09, 0});
  m.ball_contact = true;
  miss.step();
  EXPECT_TRUE(miss.of(E::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA).empty());
}

TEST(Fouls, ADefenderOtherThanTheKeeperTouchingInItsAreaGivesAPenalty) {
  Scene s;
  s.truth.ball = {-4.5, 0.5};
  auto& d = s.add(Team::Blue, 4, {-4.4, 0.5});
  d.ball_contact = true;
  auto& k = s.add(Team::Blue, 0, {-5.5, 0});  // the keeper may
  k.ball_contact = true;
  s.step();
  auto in = s.of(E::DEFENDER_IN_DEFENSE_AREA);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].event.defender_in_defense_area().by_bot(), 4u);
  EXPECT_EQ(in[0].sanction, Sanction::Penalty);
}

TEST(Fouls, KickTooFastStopsTheGameButNotAt6p5) {
  Scene s;
  s.add(Team::Yellow, 1, {0, 0});
  s.step();
  s.truth.kicks = 1;
  s.truth.last_kick_team = Team::Yellow;
  s.truth.last_kick_id = 1;
  s.truth.last_kick_speed = 6.5;
  s.truth.ball_vel = {6.5, 0};
  s.step();
  EXPECT_TRUE(s.of(E::BOT_KICKED_BALL_TOO_FAST).empty());
  s.truth.kicks = 2;
  s.truth.last_kick_speed = 6.9;
  s.step();
  auto fast = s.of(E::BOT_KICKED_BALL_TOO_FAST);
  ASSERT_EQ(fast.size(), 1u);
  EXPECT_TRUE(fast[0].stops);
  EXPECT_EQ(fast[0].offender, Team::Yellow);
}

TEST(Fouls, DoubleTouchByTheKickerBeforeAnyoneElse) {
  Scene s;
  auto& k = s.add(Team::Blue, 2, {0, 0});
  s.g.kicker = std::make_pair(Team::Blue, 2);
  k.ball_contact = true;  // still touching as the ball enters play: not yet a second touch
  s.step(3);
  EXPECT_TRUE(s.of(E::ATTACKER_DOUBLE_TOUCHED_BALL).empty());
  s.bot(Team::Blue, 2).ball_contact = false;  // the ball left it
  s.step(10);
  s.bot(Team::Blue, 2).ball_contact = true;   // and it touches again
  s.step();
  auto twice = s.of(E::ATTACKER_DOUBLE_TOUCHED_BALL);
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_TRUE(twice[0].stops);
  // Once another robot touched it the match clears the kicker: no foul.
  Scene ok;
  auto& k2 = ok.add(Team::Blue, 2, {0, 0});
  ok.g.kicker = std::make_pair(Team::Blue, 2);
  k2.ball_contact = false;
  ok.step(5);
  ok.g.kicker.reset();
  ok.bot(Team::Blue, 2).ball_contact = true;
  ok.step();
  EXPECT_TRUE(ok.of(E::ATTACKER_DOUBLE_TOUCHED_BALL).empty());
}

TEST(Fouls, DribblingFurtherThanOneMetre) {
  Scene s;
  s.truth.ball = {0, 0};
  s.truth.ball_vel = {1.0, 0};
  auto& r = s.add(Team::Yellow, 5, {-0.11, 0}, {1.0, 0});
  r.ball_contact = true;
  s.step(95);  // 0.95 m
  EXPECT_TRUE(s.of(E::BOT_DRIBBLED_BALL_TOO_FAR).empty());
  s.step(10);
  auto far = s.of(E::BOT_DRIBBLED_BALL_TOO_FAR);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_NEAR(far[0].where.x, 0.01, 1e-6);  // from where the dribbling began
  // Letting go resets the distance.
  Scene apart;
  apart.truth.ball_vel = {1.0, 0};
  auto& a = apart.add(Team::Yellow, 5, {-0.11, 0}, {1.0, 0});
  a.ball_contact = true;
  apart.step(60);
  apart.bot(Team::Yellow, 5).ball_contact = false;
  apart.step();
  apart.bot(Team::Yellow, 5).ball_contact = true;
  apart.step(60);
  EXPECT_TRUE(apart.of(E::BOT_DRIBBLED_BALL_TOO_FAR).empty());
}

TEST(Fouls, TooFastAndTooCloseInStopAfterTheGracePeriodButNotAt55Centimetres) {
  Scene s;
  s.g.command = R::STOP;
  s.g.in_play = false;
  s.g.since_command_s = 0;
  s.truth.ball = {1, 1};
  s.add(Team::Blue, 1, {1.55, 1});                // 0.55 m: fine
  s.add(Team::Yellow, 1, {1, 1.45});              // 0.45 m: too close
  s.add(Team::Yellow, 2, {-2, -2}, {1.6, 0});     // too fast
  s.step(150);  // within the grace period
  EXPECT_TRUE(s.seen.empty());
  s.bot(Team::Yellow, 2).vel = {0, 1.6};
  s.step(100);
  auto close = s.of(E::UNSPORTING_BEHAVIOR_MINOR);
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(close[0].offender, Team::Yellow);
  auto fast = s.of(E::BOT_TOO_FAST_IN_STOP);
  ASSERT_EQ(fast.size(), 1u);
  EXPECT_EQ(fast[0].event.bot_too_fast_in_stop().by_bot(), 2u);
}

TEST(Fouls, DefenderTooCloseToTheKickPointOfTheOpponentsFreeKick) {
  Scene s;
  s.g.command = R::DIRECT_FREE_BLUE;
  s.g.in_play = false;
  s.g.set_piece = Team::Blue;
  s.g.since_command_s = 2.5;
  s.truth.ball = {2, 2};
  s.add(Team::Blue, 1, {2.1, 2});     // the kicker may be close
  s.add(Team::Yellow, 3, {2.4, 2});   // 0.4 m
  s.add(Team::Yellow, 4, {2, 2.55});  // 0.55 m
  s.step();
  auto close = s.of(E::DEFENDER_TOO_CLOSE_TO_KICK_POINT);
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(close[0].event.defender_too_close_to_kick_point().by_bot(), 3u);
  EXPECT_FALSE(close[0].stops);
}

TEST(Fouls, StandingOnTheBallPlacementLineLongerThanTheGraceTime) {
  Scene s;
  s.g.command = R::BALL_PLACEMENT_YELLOW;
  s.g.in_play = false;
  s.g.set_piece = Team::Yellow;
  s.g.placement_target = Vec2{3, 0};
  s.truth.ball = {0, 0};
  s.add(Team::Blue, 1, {1.5, 0.3});   // on the line
  s.add(Team::Blue, 2, {1.5, 0.6});   // 0.6 m off it
  s.add(Team::Yellow, 1, {0.1, 0});   // the placer itself
  s.step(190);
  EXPECT_TRUE(s.of(E::BOT_INTERFERED_PLACEMENT).empty());
  s.step(20);
  auto in = s.of(E::BOT_INTERFERED_PLACEMENT);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].event.bot_interfered_placement().by_bot(), 1u);
}

TEST(Fouls, TheBallKeptInADefenseAreaTooLong) {
  Scene s;
  s.truth.ball = {5.5, 0.2};
  s.add(Team::Yellow, 0, {5.6, 0.2});
  s.step(490);
  EXPECT_TRUE(s.of(E::KEEPER_HELD_BALL).empty());
  s.step(20);
  auto held = s.of(E::KEEPER_HELD_BALL);
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].offender, Team::Yellow);
  EXPECT_TRUE(held[0].stops);
}

TEST(Fouls, ABallChippedOverTheBoundary) {
  Scene s;
  s.truth.ball = {0, 4.7};
  s.truth.ball_vel = {0, 2};
  s.truth.last_touch_team = Team::Blue;
  s.truth.last_touch_id = 1;
  s.step(4);   // 4.78: inside the 0.3 m boundary
  EXPECT_TRUE(s.of(E::BOUNDARY_CROSSING).empty());
  s.step(5);   // 4.88
  ASSERT_EQ(s.of(E::BOUNDARY_CROSSING).size(), 1u);
  EXPECT_EQ(s.of(E::BOUNDARY_CROSSING)[0].offender, Team::Blue);
}

TEST(Fouls, NothingInHalt) {
  Scene s;
  s.g.command = R::HALT;
  s.add(Team::Blue, 1, {0, 0}, {3, 0});
  s.add(Team::Yellow, 2, {0.3, 0}, {-3, 0});
  s.step(20);
  EXPECT_TRUE(s.seen.empty());
}

}  // namespace
