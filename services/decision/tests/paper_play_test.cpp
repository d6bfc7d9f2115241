// The paper's play on built scenes: what a coach would check.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "scene.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/decision/paper_play.hpp"
#include "tiki/model/ball_flat.hpp"
#include "tiki/model/robot_motion.hpp"

namespace tiki::decision {
namespace {

using model::Vec2;
using testing::of;
using testing::Scene;
using testing::target;

const model::Field kField = model::Field::division_a();

struct Rig {
  Scene sc;
  Decider d = paper_decider(Settings{}, Tactics{}, Physics{});
  std::optional<PassMapMerger::Merged> pass;
  std::optional<ShotRays> shot;
  std::optional<RunGrid> run;

  // Keeper 0 at our goal, the field robots given (ids 1..), their robots given (ids 0..).
  Rig(Vec2 ball, std::vector<Vec2> ours, std::vector<Vec2> theirs) : sc(ball) {
    clear(sc.world->ours);
    clear(sc.world->theirs);
    Scene::add(sc.world->ours, 0, {-5.8, 0});
    for (std::size_t i = 0; i < ours.size(); ++i) Scene::add(sc.world->ours, static_cast<int>(i + 1), ours[i]);
    for (std::size_t i = 0; i < theirs.size(); ++i) Scene::add(sc.world->theirs, static_cast<int>(i), theirs[i]);
    sc.command(tiki_msg_CMD_FORCE_START);
  }
  // A pass map for the next frame with these candidates (best first by score).
  void passes(std::vector<tiki_msg_PassCandidate> c) {
    PassMapMerger::Merged m;
    m.frame_id = sc.world->frame_id + 1;
    m.shards = m.shard_count = 1;
    std::sort(c.begin(), c.end(), [](auto& a, auto& b) { return a.score > b.score; });
    for (const auto& p : c) {
      auto& best = p.kind == tiki_msg_KICK_CHIP ? m.best_chip : m.best_flat;
      if (!best) best = p;
    }
    m.feasible = c;
    pass = m;
  }
  void rays(double margin) {
    ShotRays r;
    r.frame_id = sc.world->frame_id + 1;
    r.origin = sc.ball();
    r.kick_speed = 6.0;
    r.shards = r.shard_count = 1;
    r.margin.assign(32, margin);
    shot = r;
  }
  Intents decide(double now = 10.0) {
    if (pass) pass->frame_id = sc.world->frame_id + 1;
    if (shot) shot->frame_id = sc.world->frame_id + 1;
    if (run) run->frame_id = sc.world->frame_id + 1;
    const Maps m{pass ? &*pass : nullptr, shot ? &*shot : nullptr, run ? &*run : nullptr};
    ++sc.world->frame_id;
    return d.decide(*sc.world, &sc.ref, m, now);
  }
};

tiki_msg_PassCandidate cand(tiki_msg_KickKind kind, int receiver, Vec2 at, double score, double margin = 0.8,
                            Vec2 from = {0, 0}) {
  tiki_msg_PassCandidate p{};
  p.kind = kind;
  p.receiver_id = static_cast<std::uint8_t>(receiver);
  p.receive_point = msg(at);
  p.direction = (at - from).angle();
  p.kick_speed = 4.0;
  p.receive_time = 1.0;
  p.opponent_time = 1.0 + margin;
  p.margin = margin;
  p.score = score;
  return p;
}

// A zone's grid whose best point is `best`, laid out around it.
ZoneGrid zone(int index, Vec2 best) {
  ZoneGrid z;
  z.index = index;
  z.step = 0.1;
  z.nx = z.ny = 11;
  z.area = {best - Vec2{0.5, 0.5}, best + Vec2{0.5, 0.5}};
  z.best = best;
  z.best_score = 1.0;
  z.scores.assign(121, 0.0f);
  z.scores[60] = 1.0f;  // the middle
  return z;
}

const Vec2 kBall{0.0, 0.0};
// Their goal well covered: a keeper and a wall in front of it.
const std::vector<Vec2> kWall = {{5.9, 0.0}, {4.6, 0.35}, {4.6, -0.35}, {4.8, 0.0}};

TEST(Attack, AnOpenTeammateGetsThePass) {
  Rig r(kBall, {{-0.25, 0.0}, {2.5, -2.0}, {-2.0, 2.0}}, kWall);
  r.rays(-1.0);  // no safe ray
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {2.5, -2.0}, 0.5)});
  const auto v = r.decide();
  const auto& k = of(v, 1);
  ASSERT_EQ(k.kind, tiki_msg_INTENT_KICK);
  EXPECT_EQ(k.kick_kind, tiki_msg_KICK_FLAT);
  EXPECT_NEAR(target(k).x, 2.5, 1e-9);
  EXPECT_NEAR(target(k).y, -2.0, 1e-9);
  EXPECT_GT(k.kick_speed, 0.0);
  EXPECT_LE(k.kick_speed, model::rules::kMaxBallSpeed);
  const auto& rcv = of(v, 2);
  EXPECT_EQ(rcv.kind, tiki_msg_INTENT_RECEIVE);
  EXPECT_NEAR(target(rcv).x, 2.5, 1e-9);
  EXPECT_GT(rcv.ball_arrival_time, 10.0);
  EXPECT_EQ(r.d.debug().choice, tiki_msg_CHOICE_PASS);
  ASSERT_NE(r.d.debug().role_of(2), nullptr);
  EXPECT_EQ(r.d.debug().role_of(2)->role, tiki_msg_ROLE_RECEIVER);
}

TEST(Attack, ABlockedLaneGetsAChipWhenItScoresHigherByTheMargin) {
  Rig r(kBall, {{-0.25, 0.0}, {2.5, -2.0}, {3.0, 2.0}}, kWall);
  r.rays(-1.0);
  // The flat lane to 3 is blocked (the flat pass found goes to a worse spot); the chip clears it.
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {2.5, -2.0}, 0.1), cand(tiki_msg_KICK_CHIP, 3, {3.0, 2.0}, 0.6)});
  auto v = r.decide();
  ASSERT_EQ(of(v, 1).kind, tiki_msg_INTENT_KICK);
  EXPECT_EQ(of(v, 1).kick_kind, tiki_msg_KICK_CHIP);
  EXPECT_EQ(of(v, 3).kind, tiki_msg_INTENT_RECEIVE);
  // A chip only slightly better than the flat pass: the flat one.
  Rig r2(kBall, {{-0.25, 0.0}, {2.5, -2.0}, {3.0, 2.0}}, kWall);
  r2.rays(-1.0);
  r2.passes({cand(tiki_msg_KICK_FLAT, 2, {2.5, -2.0}, 0.5), cand(tiki_msg_KICK_CHIP, 3, {3.0, 2.0}, 0.6)});
  v = r2.decide();
  EXPECT_EQ(of(v, 1).kick_kind, tiki_msg_KICK_FLAT);
  EXPECT_EQ(of(v, 2).kind, tiki_msg_INTENT_RECEIVE);
}

TEST(Attack, AnOpenGoalGetsAShot) {
  // No shot/map: the decider's own search; their robots far from the shot.
  Rig r({3.5, 0.3}, {{3.25, 0.3}, {0.0, 2.0}}, {{-1.0, -3.0}, {0.0, 3.5}});
  const auto v = r.decide();
  const auto& k = of(v, 1);
  ASSERT_EQ(k.kind, tiki_msg_INTENT_KICK);
  EXPECT_NEAR(target(k).x, kField.half_length(), 1e-6);
  EXPECT_LT(std::fabs(target(k).y), kField.goal_width / 2);
  EXPECT_EQ(r.d.debug().choice, tiki_msg_CHOICE_SHOOT);
  EXPECT_FALSE(r.d.debug().shot_map_fresh);
  EXPECT_GE(r.d.debug().degraded, 1u);
  // With shot/map saying every ray is safe: a shot too.
  Rig r2({3.5, 0.3}, {{3.25, 0.3}, {0.0, 2.0}}, {{-1.0, -3.0}, {0.0, 3.5}});
  r2.rays(1e9);
  r2.decide();
  EXPECT_EQ(r2.d.debug().choice, tiki_msg_CHOICE_SHOOT);
  EXPECT_TRUE(r2.d.debug().shot_map_fresh);
}

TEST(Attack, AShotsAimIsHeldWhileTheGoalStaysOpen) {
  // Their keeper shuffles: the safe target moves a ray (0.12 m) either way, the aim does not (the
  // kicker lines up on one line).
  Rig r({3.5, 0.3}, {{3.25, 0.3}, {0.0, 2.0}}, {{5.9, 0.40}, {0.0, 3.5}});
  Vec2 first;
  std::vector<double> searched;
  for (const double keeper_y : {0.40, 0.60, 0.20}) {
    r.sc.world->theirs._buffer[0].pos.y = keeper_y;
    const auto v = r.decide();
    const auto& k = of(v, 1);
    ASSERT_EQ(k.kind, tiki_msg_INTENT_KICK);
    ASSERT_EQ(r.d.debug().choice, tiki_msg_CHOICE_SHOOT);
    if (searched.empty()) first = target(k);
    searched.push_back(r.d.debug().shot_target.y);
    EXPECT_NEAR(target(k).x, first.x, 1e-9);
    EXPECT_NEAR(target(k).y, first.y, 1e-9);
  }
  EXPECT_NE(searched[0], searched[1]) << "the search's target did move";
  EXPECT_NE(searched[0], searched[2]);
}

TEST(Attack, AWellCoveredGoalGetsNoShot) {
  Rig r({1.0, 0.0}, {{0.75, 0.0}, {-1.0, 2.0}}, kWall);
  auto v = r.decide();  // the decider's own search
  EXPECT_NE(r.d.debug().choice, tiki_msg_CHOICE_SHOOT) << r.d.debug().reason;
  EXPECT_NE(of(v, 1).kind, tiki_msg_INTENT_KICK);
  Rig r2({1.0, 0.0}, {{0.75, 0.0}, {-1.0, 2.0}}, kWall);
  r2.rays(-1.0);
  v = r2.decide();
  EXPECT_NE(r2.d.debug().choice, tiki_msg_CHOICE_SHOOT);
}

TEST(Attack, NoOptionKeepsTheBallWithinTheRulesMetre) {
  Rig r({1.0, 0.0}, {{0.75, 0.0}}, kWall);
  r.rays(-1.0);
  const auto v = r.decide();
  const auto& k = of(v, 1);
  EXPECT_EQ(k.kind, tiki_msg_INTENT_DRIBBLE_TO);
  EXPECT_LT(model::distance(target(k), r.sc.ball()), model::rules::kMaxDribbleDistance);
  EXPECT_EQ(r.d.debug().choice, tiki_msg_CHOICE_KEEP);
}

TEST(Attack, NearTheirGoalTheBallIsKeptForAShotRatherThanPassedBackOutOfTheZone) {
  // 3 m from their goal, no shot yet: the best pass goes back 3 m, out of the shot zone. The
  // attacker keeps the ball (a shot may open) for keep_max_s, then passes; a pass within the zone
  // (a cut-back across the goal) goes at once.
  const Tactics t;
  Rig r({3.0, -0.5}, {{2.75, -0.5}, {0.0, -1.5}, {4.0, 1.0}}, kWall);
  r.rays(-1.0);
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {0.0, -1.5}, 0.5, 0.8, {3.0, -0.5})});
  double now = 10.0;
  for (; now < 10.0 + t.keep_max_s - 0.05; now += 1.0 / 60) {
    const auto v = r.decide(now);
    ASSERT_EQ(of(v, 1).kind, tiki_msg_INTENT_DRIBBLE_TO) << "at " << now - 10.0 << " s";
    EXPECT_GT(target(of(v, 1)).x, 3.0) << "towards their goal";
    ASSERT_EQ(r.d.debug().choice, tiki_msg_CHOICE_KEEP);
    r.sc.world->ours._buffer[1].pos = msg(Vec2{2.75, -0.5});  // at the ball throughout
  }
  const auto late = r.decide(10.0 + t.keep_max_s + 0.1);
  EXPECT_EQ(of(late, 2).kind, tiki_msg_INTENT_RECEIVE) << "kept too long, no ray nearly safe: the pass after all";
  // The same with a ray their keeper reaches only 0.1 s before the ball: kept too long, that shot.
  Rig r3({3.0, -0.5}, {{2.75, -0.5}, {0.0, -1.5}, {4.0, 1.0}}, kWall);
  r3.rays(-1.0);
  r3.shot->margin[20] = -0.1;
  r3.passes({cand(tiki_msg_KICK_FLAT, 2, {0.0, -1.5}, 0.5, 0.8, {3.0, -0.5})});
  r3.decide(10.0);
  r3.decide(10.5);
  const auto shot = r3.decide(10.0 + t.keep_max_s + 0.1);
  ASSERT_EQ(of(shot, 1).kind, tiki_msg_INTENT_KICK);
  EXPECT_NEAR(target(of(shot, 1)).x, kField.half_length(), 1e-9);
  EXPECT_GT(target(of(shot, 1)).y, 0.0) << "ray 20 of 32 is left of the middle";
  EXPECT_EQ(r3.d.debug().choice, tiki_msg_CHOICE_SHOOT);
  EXPECT_NE(of(shot, 2).kind, tiki_msg_INTENT_RECEIVE);
  Rig r2({3.0, -0.5}, {{2.75, -0.5}, {0.0, -1.5}, {4.0, 1.0}}, kWall);
  r2.rays(-1.0);
  r2.passes({cand(tiki_msg_KICK_FLAT, 3, {4.0, 1.0}, 0.4, 0.8, {3.0, -0.5}),
             cand(tiki_msg_KICK_FLAT, 2, {0.0, -1.5}, 0.5, 0.8, {3.0, -0.5})});
  const auto v2 = r2.decide();
  EXPECT_EQ(of(v2, 3).kind, tiki_msg_INTENT_RECEIVE) << "within the zone: passed at once";
}

TEST(Attack, APassIsHeldUntilInvalidForSeveralFrames) {
  Rig r(kBall, {{-0.25, 0.0}, {2.5, -2.0}, {-2.0, 2.0}}, kWall);
  r.rays(-1.0);
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {2.5, -2.0}, 0.5)});
  r.decide();
  // The lane closes: the pass map now only has a pass to 3, but the pass is held a few frames.
  r.passes({cand(tiki_msg_KICK_FLAT, 3, {-2.0, 2.0}, 0.6)});
  const int hold = Tactics{}.hold_invalid_frames;
  for (int i = 0; i < hold - 1; ++i) {
    const auto v = r.decide();
    EXPECT_EQ(of(v, 2).kind, tiki_msg_INTENT_RECEIVE) << "frame " << i;
  }
  const auto v = r.decide();
  EXPECT_EQ(of(v, 3).kind, tiki_msg_INTENT_RECEIVE) << "dropped, the new best taken";
}

TEST(Attack, ATeammateNextToTheBallGetsNoPass) {
  Rig r(kBall, {{-0.25, 0.0}, {0.5, 0.3}, {2.5, -2.0}}, kWall);
  r.rays(-1.0);
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {0.5, 0.3}, 0.9), cand(tiki_msg_KICK_FLAT, 3, {2.5, -2.0}, 0.4)});
  const auto v = r.decide();
  ASSERT_EQ(of(v, 1).kind, tiki_msg_INTENT_KICK);
  EXPECT_NEAR(target(of(v, 1)).x, 2.5, 1e-9) << "the pass of 0.6 m is left out";
  EXPECT_EQ(of(v, 3).kind, tiki_msg_INTENT_RECEIVE);
}

TEST(Attack, TheHeldPassKeepsItsLineWhileTheMapMovesItsPoint) {
  Rig r(kBall, {{-0.25, 0.0}, {2.5, -2.0}, {-2.0, 2.0}}, kWall);
  r.rays(-1.0);
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {2.5, -2.0}, 0.5)});
  r.decide();
  // The next maps put the same receiver's best point a little elsewhere, on nearly the same lane.
  for (const Vec2 at : {Vec2{2.6, -1.9}, Vec2{2.4, -2.1}, Vec2{2.7, -2.0}}) {
    r.passes({cand(tiki_msg_KICK_FLAT, 2, at, 0.7)});
    const auto v = r.decide();
    EXPECT_NEAR(target(of(v, 1)).x, 2.5, 1e-9);
    EXPECT_NEAR(target(of(v, 1)).y, -2.0, 1e-9);
    EXPECT_NEAR(target(of(v, 2)).x, 2.5, 1e-9) << "the receiver runs to the point it was given";
  }
}

TEST(Attack, TheReceiverRedirectsAtTheGoalWhenTheBallMeetsItsFront) {
  // From the wing near their goal line back to the striker: the ball comes from the goal's side
  // (about 55 degrees from the shot's direction), the striker's front meets it facing the goal.
  Rig r({5.5, -1.5}, {{5.7, -1.6}, {4.0, -0.5}}, {{5.9, 0.0}, {0.0, 3.0}});
  r.rays(-1.0);
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {4.0, -0.5}, 0.5, 0.8, {5.5, -1.5})});
  const auto v = r.decide();
  const auto& rcv = of(v, 2);
  ASSERT_EQ(rcv.kind, tiki_msg_INTENT_RECEIVE);
  EXPECT_TRUE(rcv.has_redirect);
  EXPECT_NEAR(rcv.redirect_target.x, kField.half_length(), 1e-9);
  // From the wing level with the striker (the ball would come from its side, 130 degrees off the
  // goal) or from behind it: it receives first.
  for (const Vec2 from : {Vec2{3.0, -3.5}, Vec2{1.0, -0.5}}) {
    Rig r2(from, {{from.x - 0.25, from.y}, {4.0, -0.5}}, {{5.9, 0.0}, {0.0, 3.0}});
    r2.rays(-1.0);
    r2.passes({cand(tiki_msg_KICK_FLAT, 2, {4.0, -0.5}, 0.5, 0.8, from)});
    const auto v2 = r2.decide();
    EXPECT_FALSE(of(v2, 2).has_redirect) << from.x << ", " << from.y;
  }
}

TEST(FreeKick, TheTimingMakesBallAndReceiverArriveTogether) {
  // The receiver is far from the pass point: the kicker waits for its run.
  Rig r(kBall, {{-0.3, 0.0}, {-1.0, 3.0}, {-2.0, -2.0}}, kWall);
  r.sc.command(tiki_msg_CMD_OUR_DIRECT_FREE);
  r.sc.ref.current_action_time_remaining = 5.0;
  r.rays(-1.0);
  const Vec2 at{2.0, 2.5};
  r.passes({cand(tiki_msg_KICK_FLAT, 2, at, 0.5)});
  const auto v = r.decide();
  const auto& k = of(v, 1);
  ASSERT_EQ(k.kind, tiki_msg_INTENT_KICK);
  const auto& rcv = of(v, 2);
  ASSERT_EQ(rcv.kind, tiki_msg_INTENT_RECEIVE);
  EXPECT_GT(r.d.debug().kick_wait, 0.0) << "the receiver runs first";
  EXPECT_GT(k.kick_not_before, 10.0);
  EXPECT_LT(k.kick_not_before, 10.0 + model::rules::kFreeKickTimeS) << "within the rules' time";
  // When both get there: the ball from the kick (kicked at kick_not_before at the earliest).
  const Physics ph;
  const double t_r = model::time_to_reach(ph.ours, Vec2{-1.0, 3.0}, Vec2{}, at);
  const auto ball = model::FlatBall::kick(ph.ball, kBall, k.kick_speed, at.angle());
  const double t_ball = k.kick_not_before - 10.0 + ball.time_at_distance(at.norm());
  EXPECT_NEAR(t_ball - t_r, Tactics{}.receive_buffer, 0.3) << "ball " << t_ball << " s, receiver " << t_r << " s";
  EXPECT_NEAR(rcv.ball_arrival_time - 10.0, t_ball, 0.05);

  // A receiver already at the point: the kicker kicks first, at once.
  Rig r2(kBall, {{-0.3, 0.0}, {2.0, 2.4}, {-2.0, -2.0}}, kWall);
  r2.sc.command(tiki_msg_CMD_OUR_DIRECT_FREE);
  r2.rays(-1.0);
  r2.passes({cand(tiki_msg_KICK_FLAT, 2, at, 0.5)});
  const auto v2 = r2.decide();
  EXPECT_LE(r2.d.debug().kick_wait, 0.0);
  EXPECT_EQ(of(v2, 1).kick_not_before, 0.0);
}

TEST(FreeKick, TheBestPassPointIsKeptReadyInStop) {
  Rig r(kBall, {{-1.0, 0.0}, {1.0, 3.0}, {-2.0, -2.0}}, kWall);
  r.sc.command(tiki_msg_CMD_STOP);
  r.rays(-1.0);
  const Vec2 at{2.0, 2.5};
  r.passes({cand(tiki_msg_KICK_FLAT, 2, at, 0.5)});
  const auto v = r.decide();
  bool someone = false;
  for (const auto& i : v) someone |= model::distance(target(i), at) < 1e-6;
  EXPECT_TRUE(someone) << "a robot waits at the pass point";
}

TEST(Running, TheZonesFollowTheBall) {
  Rig r(kBall, {{-0.25, 0.0}, {1.0, 2.0}, {1.0, -2.0}, {-2.0, 0.0}, {-2.0, 1.0}}, {{5.9, 0.0}});
  RunGrid g;
  g.shards = g.shard_count = 1;
  g.ball = kBall;
  const Vec2 best[4] = {{0.5, -2.5}, {0.5, 2.5}, {3.0, -1.5}, {3.0, 1.5}};
  for (int i = 0; i < 4; ++i) g.zones[i] = zone(i, best[i]);
  r.run = g;
  r.decide();
  auto runners = [&] {
    std::map<int, Vec2> out;  // zone -> target
    for (const auto& n : r.d.debug().roles) {
      if (n.role == tiki_msg_ROLE_RUNNER) out[n.zone] = n.target;
    }
    return out;
  };
  auto a = runners();
  ASSERT_GE(a.size(), 2u);
  for (const auto& [z, p] : a) EXPECT_LT(model::distance(p, best[z - 1]), 1e-9) << "zone " << z;
  // The ball moves 1.5 m up the field: so do the zones and their best points, and the runners.
  const Vec2 shift{1.5, 0.5};
  r.sc.set_ball(kBall + shift);
  Scene::add(r.sc.world->ours, 9, kBall + shift - Vec2{0.25, 0});
  g.ball = kBall + shift;
  for (int i = 0; i < 4; ++i) g.zones[i] = zone(i, best[i] + shift);
  r.run = g;
  r.decide();
  auto b = runners();
  ASSERT_GE(b.size(), 2u);
  for (const auto& [z, p] : b) EXPECT_LT(model::distance(p, best[z - 1] + shift), 1e-9) << "zone " << z;
}

TEST(Running, ARunnerStaysAMetreFromTheBall) {
  // Deep in their half the zones lie about the ball: zone IV's best point is 0.3 m from it, in
  // the attacker's way. Its runner takes the zone's best point at least a metre from the ball.
  const Vec2 ball{3.8, 0.3};
  Rig r(ball, {{3.55, 0.3}, {2.0, 2.0}, {2.0, -2.0}, {1.0, 0.0}}, {{5.9, 0.0}});
  RunGrid g;
  g.shards = g.shard_count = 1;
  g.ball = ball;
  const Vec2 best[4] = {{2.0, 2.5}, {2.0, -2.5}, {3.0, 2.0}, {3.9, 0.0}};
  for (int i = 0; i < 4; ++i) g.zones[i] = zone(i, best[i]);
  ZoneGrid& iv = *g.zones[3];
  iv.area = {{3.0, -1.0}, {4.0, 0.0}};  // 11 by 11 points, 0.1 m apart
  iv.scores.assign(121, 0.0f);
  iv.scores[10 * 11 + 9] = 1.0f;        // (3.9, 0.0): the best, by the ball
  iv.scores[2 * 11 + 4] = 0.5f;         // (3.4, -0.8): the best a metre off
  r.run = g;
  r.decide();
  bool seen = false;
  for (const auto& n : r.d.debug().roles) {
    if (n.role != tiki_msg_ROLE_RUNNER) continue;
    EXPECT_GE(model::distance(n.target, ball), 1.0) << "zone " << n.zone;
    if (n.zone == 4) {
      seen = true;
      EXPECT_NEAR(n.target.x, 3.4, 1e-9);
      EXPECT_NEAR(n.target.y, -0.8, 1e-9);
    }
  }
  EXPECT_TRUE(seen) << "zone IV has a runner";
}

TEST(Running, WithThreeRobotsTheRunnersGoToZonesThreeAndFour) {
  Rig r(kBall, {{-0.25, 0.0}, {-1.0, 2.0}, {-1.0, -2.0}}, {{5.9, 0.0}});
  RunGrid g;
  g.shards = g.shard_count = 1;
  const Vec2 best[4] = {{0.5, -2.5}, {0.5, 2.5}, {3.0, -1.5}, {3.0, 1.5}};
  for (int i = 0; i < 4; ++i) g.zones[i] = zone(i, best[i]);
  r.run = g;
  const auto v = r.decide();
  std::vector<int> zones;
  for (const auto& n : r.d.debug().roles) {
    if (n.role == tiki_msg_ROLE_RUNNER) zones.push_back(n.zone);
  }
  std::sort(zones.begin(), zones.end());
  EXPECT_EQ(zones, (std::vector<int>{3, 4}));
  for (int id : {2, 3}) EXPECT_EQ(of(v, id).kind, tiki_msg_INTENT_GO_TO);
}

TEST(Running, TheZoneHoldingThePassPointIsSkipped) {
  Rig r(kBall, {{-0.25, 0.0}, {2.0, 1.0}, {-1.0, -2.0}, {-1.0, 2.0}}, kWall);
  RunGrid g;
  g.shards = g.shard_count = 1;
  const Vec2 best[4] = {{0.5, -2.5}, {0.5, 2.5}, {3.0, -1.5}, {3.0, 1.5}};
  for (int i = 0; i < 4; ++i) g.zones[i] = zone(i, best[i]);
  r.run = g;
  r.rays(-1.0);
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {3.2, 1.4}, 0.5)});  // in zone IV
  r.decide();
  for (const auto& n : r.d.debug().roles) {
    if (n.role == tiki_msg_ROLE_RUNNER) { EXPECT_NE(n.zone, 4); }
  }
}

TEST(Roles, NoFlickerOnAStaticScene) {
  Rig r({0.5, 0.5}, {{0.0, 0.0}, {1.0, 1.0}, {1.2, -1.0}, {-1.0, 0.5}, {-2.0, -1.0}, {-3.0, 1.5}, {2.0, 2.0},
                     {-1.5, -3.0}, {0.5, -2.5}, {-4.0, 0.5}},
        {{5.9, 0.0}, {1.0, 0.2}, {-2.0, 1.0}, {-3.0, -1.0}, {0.0, 3.0}, {2.0, -2.0}, {-1.0, -1.5}});
  r.rays(-1.0);
  r.decide();
  std::map<int, std::pair<int, int>> first;
  for (const auto& n : r.d.debug().roles) first[n.robot] = {n.role, n.zone};
  ASSERT_EQ(first.size(), 11u);
  for (int frame = 0; frame < 100; ++frame) {
    r.decide();
    for (const auto& n : r.d.debug().roles) {
      EXPECT_EQ(first[n.robot], std::make_pair(static_cast<int>(n.role), n.zone)) << "robot " << n.robot << " frame " << frame;
    }
  }
}

TEST(Roles, FromOneToElevenRobotsEveryoneGetsOneFiniteIntent) {
  for (int n = 0; n <= 10; ++n) {
    std::vector<Vec2> ours;
    for (int i = 0; i < n; ++i) ours.push_back({-4.0 + 0.8 * i, std::sin(i) * 3.0});
    Rig r({0.3, -0.2}, ours, kWall);
    r.rays(-1.0);
    for (int frame = 0; frame < 3; ++frame) {
      const auto v = r.decide();
      EXPECT_EQ(v.size(), static_cast<std::size_t>(n + 1));
      for (const auto& i : v) EXPECT_TRUE(testing::finite(i));
      EXPECT_EQ(r.d.debug().roles.size(), static_cast<std::size_t>(n + 1));
    }
  }
}

TEST(Roles, TheRefereesAllowedNumberIsKept) {
  Rig r({0.3, -0.2}, {{0, 1}, {0, 2}, {0, -1}, {-1, 0}, {-2, 0}}, kWall);
  r.sc.ref.ours.max_allowed_bots = 4;
  const auto v = r.decide();
  int off = 0;
  for (const auto& n : r.d.debug().roles) off += n.role == tiki_msg_ROLE_OFF;
  EXPECT_EQ(off, 2);
  EXPECT_EQ(v.size(), 6u);
}

TEST(Defense, KeeperDefendersAndMarkersWhenTheyHaveTheBall) {
  // Their robot on the ball in our half; two more of theirs free near our goal.
  Rig r({-2.0, 0.5}, {{2.0, 0.0}, {1.0, 2.0}, {1.0, -2.0}, {0.0, 0.0}, {-1.0, 3.0}},
        {{5.9, 0.0}, {-1.8, 0.5}, {-3.0, 2.0}, {-3.5, -1.5}});
  r.rays(-1.0);
  const auto v = r.decide();
  EXPECT_EQ(of(v, 0).kind, tiki_msg_INTENT_KEEP_GOAL);
  int defenders = 0, markers = 0;
  for (const auto& i : v) {
    if (i.kind == tiki_msg_INTENT_DEFEND) {
      ++defenders;
      // On the line of our defense area (just outside it).
      const auto area = kField.our_defense_area();
      EXPECT_FALSE(area.contains(target(i)));
      EXPECT_TRUE(area.grown(0.3).contains(target(i)));
    }
    if (i.kind == tiki_msg_INTENT_MARK) {
      ++markers;
      EXPECT_TRUE(i.opponent_id == 2 || i.opponent_id == 3);
    }
  }
  EXPECT_GE(defenders, 1);
  EXPECT_GE(markers, 1);
}

TEST(Defense, TheKeeperClearsABallAtRestInOurDefenseArea) {
  // The ball stopped in our area beside the keeper: only the keeper may play it (and may not hold
  // it); it chips it out, nobody else is sent in.
  Rig r({-5.2, 0.8}, {{-3.5, 1.0}, {0.0, 2.5}, {-2.0, -2.0}}, {{5.9, 0.0}, {-3.0, 0.5}});
  r.rays(-1.0);
  const auto v = r.decide();
  const auto& k = of(v, 0);
  ASSERT_EQ(k.kind, tiki_msg_INTENT_KICK);
  EXPECT_EQ(k.kick_kind, tiki_msg_KICK_CHIP);
  EXPECT_FALSE(kField.our_defense_area().contains(target(k))) << "out of our area";
  EXPECT_GT(target(k).y, 0.0) << "to the ball's wing, not across our goal";
  for (const auto& i : v) {
    if (i.robot_id == 0) continue;
    EXPECT_NE(i.kind, tiki_msg_INTENT_KICK) << int(i.robot_id);
    EXPECT_FALSE(kField.our_defense_area().contains(target(i))) << int(i.robot_id) << " kind " << int(i.kind) << " at " << target(i).x << ", " << target(i).y;
  }
}

TEST(Defense, WeInterceptTheirPassWhenWeGetThereFirst) {
  Rig r({1.0, 0.0}, {{-1.0, -0.5}, {2.0, 3.0}}, {{5.9, 0.0}, {1.2, 0.0}, {-3.0, -1.0}});
  r.sc.world->ball.vel = {-3.0, -0.3};  // their pass towards their robot at (-3, -1)
  r.rays(-1.0);
  const auto v = r.decide();
  EXPECT_EQ(of(v, 1).kind, tiki_msg_INTENT_INTERCEPT);
}

TEST(BadInput, AMapWithNonFiniteNumbersNeverReachesARobot) {
  Rig r(kBall, {{-0.25, 0.0}, {2.5, -2.0}}, kWall);
  r.rays(-1.0);
  auto p = cand(tiki_msg_KICK_FLAT, 2, {2.5, -2.0}, 0.5);
  p.receive_point.x = std::nan("");
  r.passes({p});
  const auto v = r.decide();
  for (const auto& i : v) EXPECT_TRUE(testing::finite(i));
}

TEST(Debug, TheAccountSaysWhatWasDecided) {
  Rig r(kBall, {{-0.25, 0.0}, {2.5, -2.0}}, kWall);
  r.rays(-1.0);
  r.passes({cand(tiki_msg_KICK_FLAT, 2, {2.5, -2.0}, 0.5)});
  r.decide();
  dds::Sample<tiki_msg_DecisionDebug> m(&tiki_msg_DecisionDebug_desc);
  to_msg(r.d.debug(), "decision", *r.sc.world, 11.0, *m);
  to_msg(r.d.debug(), "decision", *r.sc.world, 11.0, *m);  // twice: the sequences are reused
  EXPECT_EQ(m->roles._length, 3u);
  EXPECT_EQ(m->choice, tiki_msg_CHOICE_PASS);
  EXPECT_TRUE(m->has_pass);
  EXPECT_EQ(m->pass.receiver_id, 2);
  EXPECT_TRUE(m->pass_map_fresh);
  EXPECT_EQ(m->pass_shards, 1);  // the one shard the rig's map has, of one
  EXPECT_EQ(m->pass_shard_count, 1);
  EXPECT_TRUE(m->shot_map_fresh);
  EXPECT_FALSE(m->run_map_fresh);
  EXPECT_EQ(str(m->phase), "running");
}

}  // namespace
}  // namespace tiki::decision
