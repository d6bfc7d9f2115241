// FrameCommands: one command and one skill state per robot of ours for each world state, stamped
// with the state's frame, capture time and the set's size; the newest intent per robot; a stop
// without one, with a stale one or a stale world state.
#include <gtest/gtest.h>

#include <cmath>

#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/skills/frame_commands.hpp"

using namespace tiki;

namespace {

dds::Sample<tiki_msg_WorldState> world(std::uint64_t frame, double t_capture,
                                       std::initializer_list<int> ids) {
  dds::Sample<tiki_msg_WorldState> w{&tiki_msg_WorldState_desc};
  w->frame_id = frame;
  w->t_capture = t_capture;
  w->ball.pos = {0.0, 3.0};
  for (int id : ids) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {-1.0 * id, 0.0};
    push(w->ours, r);
  }
  return w;
}

tiki_msg_RobotIntent go_to(int id, double x, double t, std::uint64_t frame) {
  tiki_msg_RobotIntent i{};
  i.robot_id = static_cast<std::uint8_t>(id);
  i.kind = tiki_msg_INTENT_GO_TO;
  i.target = {x, 0.0};
  i.t_issued = t;
  i.frame_id = frame;
  set_str(i.decider, "primary");
  return i;
}

}  // namespace

TEST(FrameCommands, EveryRobotOfTheStateStampedWithItsFrame) {
  const skills::Settings s;
  skills::FrameCommands f(s);
  ASSERT_TRUE(f.set_intent(go_to(2, 3.0, 10.0, 6)));
  EXPECT_EQ(f.decider(), "primary");
  const auto w = world(7, 9.99, {0, 2, 5, 16});  // 16: no team has it
  const auto out = f.on_world(*w, 10.01);
  ASSERT_EQ(out.commands.size(), 3u);
  ASSERT_EQ(out.states.size(), 3u);
  for (const auto& c : out.commands) {
    EXPECT_EQ(c.frame_id, 7u) << "the world frame answered, not the intent's";
    EXPECT_DOUBLE_EQ(c.t_capture, 9.99);
    EXPECT_EQ(c.set_size, 3);
    EXPECT_DOUBLE_EQ(c.t_issued, 10.01);
  }
  EXPECT_EQ(out.commands[0].robot_id, 0);
  EXPECT_EQ(out.commands[0].vel_forward, 0.0) << "no intent: a stop";
  EXPECT_EQ(out.states[0].phase, tiki_msg_SKILL_STOPPED);
  EXPECT_EQ(out.states[1].kind, tiki_msg_INTENT_GO_TO);
  EXPECT_EQ(out.states[1].phase, tiki_msg_SKILL_GOING);
  EXPECT_EQ(out.states[1].intent_frame_id, 6u);
  EXPECT_EQ(out.states[1].frame_id, 7u);
  EXPECT_EQ(str(out.states[1].decider), "primary");
  // Its way: to the intent's target, round robot 0 standing on the straight line at (0, 0).
  EXPECT_TRUE(out.states[1].moving);
  EXPECT_DOUBLE_EQ(out.states[1].goal.x, 3.0);
  EXPECT_GT(std::abs(out.states[1].way.y), 0.18) << "beside robot 0: " << out.states[1].way.x << ", " << out.states[1].way.y;
  EXPECT_FALSE(out.states[0].moving);
  const auto next = f.on_world(*world(8, 10.006, {0, 2, 5}), 10.02);
  ASSERT_EQ(next.commands.size(), 3u);
  EXPECT_EQ(next.commands[1].frame_id, 8u);
  EXPECT_GT(next.commands[1].vel_forward, 0.0) << "robot 2 drives towards x = 3";
  EXPECT_DOUBLE_EQ(next.states[1].t_phase, 10.01) << "still going since the first frame";
  EXPECT_FALSE(f.set_intent(go_to(16, 1.0, 10.0, 6)));
}

TEST(FrameCommands, StaleIntentOrWorldStateStops) {
  const skills::Settings s;
  skills::FrameCommands f(s);
  ASSERT_TRUE(f.set_intent(go_to(1, 3.0, 10.0, 1)));
  auto out = f.on_world(*world(2, 10.0 + s.intent_timeout + 0.1, {1}), 10.0 + s.intent_timeout + 0.11);
  EXPECT_EQ(out.commands[0].vel_forward, 0.0);
  EXPECT_EQ(out.commands[0].vel_left, 0.0);
  EXPECT_EQ(out.states[0].phase, tiki_msg_SKILL_STOPPED);
  EXPECT_EQ(str(out.states[0].note), "intent stale");
  ASSERT_TRUE(f.set_intent(go_to(1, 3.0, 20.0, 3)));
  out = f.on_world(*world(3, 20.0 - s.world_timeout - 0.1, {1}), 20.0);
  EXPECT_EQ(out.commands[0].vel_forward, 0.0);
  EXPECT_EQ(out.commands[0].vel_left, 0.0);
  EXPECT_EQ(str(out.states[0].note), "world state stale");
}
