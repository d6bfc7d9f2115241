// The simple play: who chases the ball, the keeper, the formation, and the referee's HALT and STOP.
#include <gtest/gtest.h>

#include <cmath>

#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/decision/simple_play.hpp"
#include "scene.hpp"

using namespace tiki;

namespace {

dds::Sample<tiki_msg_WorldState> scene() {
  dds::Sample<tiki_msg_WorldState> w(&tiki_msg_WorldState_desc);
  w->ball.pos = {1.0, 0.5};
  for (int id = 0; id < 4; ++id) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {-3.0 + id, 0.0};  // robot 3 at (0, 0) is nearest the ball
    push(w->ours, r);
  }
  return w;
}

using decision::testing::of;

decision::Intents decide(const tiki_msg_WorldState& w, const tiki_msg_RefereeState* r,
                         const tiki_msg_PassCandidate* pass, const decision::Settings& s) {
  auto d = decision::simple_decider(s);
  return d.decide(w, r, pass, 1.0);
}

}  // namespace

TEST(SimplePlay, NearestChasesOthersTakeDistinctSpots) {
  auto w = scene();
  decision::Settings s;
  s.play_without_referee = true;
  auto v = decide(*w, nullptr, nullptr, s);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(of(v, 3).kind, tiki_msg_INTENT_KICK) << "no pass: a shot at the goal's centre";
  EXPECT_DOUBLE_EQ(of(v, 3).target.x, s.field.length / 2);
  EXPECT_DOUBLE_EQ(of(v, 3).target.y, 0.0);
  EXPECT_EQ(of(v, 3).kick_kind, tiki_msg_KICK_FLAT);
  for (int id = 0; id < 3; ++id) {
    EXPECT_EQ(of(v, id).kind, tiki_msg_INTENT_GO_TO);
    EXPECT_LT(of(v, id).target.x, 0.0);  // our half
    for (int other = id + 1; other < 3; ++other) {
      EXPECT_GT(std::hypot(of(v, id).target.x - of(v, other).target.x,
                           of(v, id).target.y - of(v, other).target.y), 0.5);
    }
  }
  EXPECT_EQ(str(of(v, 0).decider), "decision");
}

TEST(SimplePlay, HaltedWithoutRefereeByDefaultAndOnHalt) {
  auto w = scene();
  for (auto& i : decide(*w, nullptr, nullptr, {})) EXPECT_EQ(i.kind, tiki_msg_INTENT_STOP);
  tiki_msg_RefereeState r{};
  r.command = tiki_msg_CMD_HALT;
  r.ours.max_allowed_bots = 11;
  decision::Settings s;
  s.play_without_referee = true;
  for (auto& i : decide(*w, &r, nullptr, s)) EXPECT_EQ(i.kind, tiki_msg_INTENT_STOP);
}

TEST(SimplePlay, StopKeepsOffTheBallSlowlyAndKeeperGuards) {
  auto w = scene();
  tiki_msg_RefereeState r{};
  r.command = tiki_msg_CMD_STOP;
  r.ours.goalie = 0;
  r.ours.max_allowed_bots = 11;
  auto v = decide(*w, &r, nullptr, {});
  EXPECT_EQ(of(v, 0).kind, tiki_msg_INTENT_KEEP_GOAL);
  for (const auto& i : v) {
    EXPECT_TRUE(i.avoid_ball);
    EXPECT_GT(i.max_speed, 0.0);
    EXPECT_LE(i.max_speed, 1.5);
    if (i.kind == tiki_msg_INTENT_KEEP_GOAL) continue;
    EXPECT_EQ(i.kind, tiki_msg_INTENT_GO_TO);
    EXPECT_GE(std::hypot(i.target.x - 1.0, i.target.y - 0.5), 0.5 + decision::testing::kRobotRadius);
  }
}

TEST(SimplePlay, TheChaserKicksTheBestPassToItsReceivePoint) {
  auto w = scene();
  decision::Settings s;
  s.play_without_referee = true;
  tiki_msg_PassCandidate pass{};
  pass.kind = tiki_msg_KICK_CHIP;
  pass.direction = 0.8;
  pass.kick_speed = 3.5;
  pass.receive_point = {2.5, 2.0};
  auto v = decide(*w, nullptr, &pass, s);
  EXPECT_EQ(of(v, 3).kind, tiki_msg_INTENT_KICK);
  EXPECT_DOUBLE_EQ(of(v, 3).target.x, 2.5);
  EXPECT_DOUBLE_EQ(of(v, 3).target.y, 2.0);
  EXPECT_EQ(of(v, 3).kick_kind, tiki_msg_KICK_CHIP);
  EXPECT_DOUBLE_EQ(of(v, 3).kick_speed, 3.5);
  EXPECT_EQ(of(v, 3).frame_id, w->frame_id);
}
