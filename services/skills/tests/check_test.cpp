// Bad intents: refused (the robot stops, skills/state says why) or clamped, and counted per kind;
// nothing unsafe reaches a command.
#include <gtest/gtest.h>

#include <limits>

#include "sim_loop.hpp"

using namespace tiki;
using skills::testing::intent;

namespace {

dds::Sample<tiki_msg_WorldState> one_robot(double t) {
  dds::Sample<tiki_msg_WorldState> w{&tiki_msg_WorldState_desc};
  w->t_capture = t;
  w->ball.pos = {1.0, 1.0};
  tiki_msg_RobotState r{};
  r.id = 4;
  push(w->ours, r);
  return w;
}

}  // namespace

TEST(BadIntents, RefusedAndCountedAndTheRobotStops) {
  const skills::Settings s;
  skills::FrameCommands f(s);
  auto nan = intent(4, tiki_msg_INTENT_GO_TO, 1.0, 0.0, 10.0);
  nan.target.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.set_intent(nan));
  EXPECT_EQ(f.bad_input().count("non_finite"), 1u);
  auto out = f.on_world(*one_robot(10.0), 10.01);
  EXPECT_EQ(out.commands[0].vel_forward, 0.0);
  EXPECT_EQ(out.commands[0].vel_left, 0.0);
  EXPECT_EQ(out.states[0].phase, tiki_msg_SKILL_REFUSED);
  EXPECT_EQ(out.states[0].kind, tiki_msg_INTENT_GO_TO);
  EXPECT_NE(str(out.states[0].note).find("non_finite"), std::string::npos);

  EXPECT_FALSE(f.set_intent(intent(4, tiki_msg_INTENT_GO_TO, 20.0, 0.0, 10.0)));
  EXPECT_EQ(f.bad_input().count("outside_field"), 1u);
  EXPECT_FALSE(f.set_intent(intent(16, tiki_msg_INTENT_GO_TO, 1.0, 0.0, 10.0)));
  EXPECT_EQ(f.bad_input().count("unknown_robot"), 1u);
  auto mark = intent(4, tiki_msg_INTENT_MARK, 0, 0, 10.0);
  mark.opponent_id = 200;
  EXPECT_FALSE(f.set_intent(mark));
  EXPECT_EQ(f.bad_input().count("unknown_robot"), 2u);
  auto odd = intent(4, static_cast<tiki_msg_IntentKind>(tiki_msg_INTENT_DRAG + 1), 0, 0, 10.0);
  EXPECT_FALSE(f.set_intent(odd));
  EXPECT_EQ(f.bad_input().count("unknown_kind"), 1u);  // a newer decider's kind
  auto slow = intent(4, tiki_msg_INTENT_GO_TO, 1.0, 0.0, 10.0);
  slow.max_speed = -1;
  EXPECT_FALSE(f.set_intent(slow));
  EXPECT_EQ(f.bad_input().count("out_of_range"), 1u);

  // A good intent after them is followed again.
  EXPECT_TRUE(f.set_intent(intent(4, tiki_msg_INTENT_GO_TO, 1.0, 0.0, 10.0)));
  out = f.on_world(*one_robot(10.02), 10.03);
  EXPECT_EQ(out.states[0].phase, tiki_msg_SKILL_GOING);
}

TEST(BadIntents, AKickAboveTheLimitIsClampedAndCounted) {
  skills::testing::SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 1, {-1.0, 0.0}, 0.0);
  double fastest = 0;
  loop.run(6.0, [&](skills::FrameCommands& f, double now) {
    auto in = intent(1, tiki_msg_INTENT_KICK, 3.0, 0.0, now);
    in.kick_speed = 9.0;
    f.set_intent(in);
    for (const auto& c : loop.last().commands) fastest = std::max(fastest, c.kick_speed);
  });
  EXPECT_GT(loop.world().kicks(), 0u);
  EXPECT_LE(fastest, loop.settings.ball.max_speed);
  EXPECT_LE(loop.world().last_kick_speed(), loop.settings.ball.max_speed);
  EXPECT_GT(loop.frame().bad_input().count("kick_speed_clamped"), 0u);
}
