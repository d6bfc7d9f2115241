// The baseline decider's own play: its keeper on the goal line, its chaser shooting at the goal's
// centre, two robots on the shot line in front of our defense area.
#include <gtest/gtest.h>

#include <cmath>

#include "scene.hpp"
#include "tiki/decision/baseline.hpp"

using namespace tiki;
using decision::testing::of;
using decision::testing::Scene;
using decision::testing::target;

TEST(Baseline, KeeperOnItsGoalLineChaserShootsAtTheGoal) {
  const model::Field field = model::Field::division_a();
  for (const model::Vec2 ball : {model::Vec2{1.0, 0.5}, model::Vec2{-3.0, -2.5}, model::Vec2{-5.0, 3.0}}) {
    Scene sc(ball);
    auto d = decision::baseline_decider({});
    sc.command(tiki_msg_CMD_FORCE_START);
    const auto v = sc.decide(d);
    const auto& k = of(v, 0);
    EXPECT_EQ(k.kind, tiki_msg_INTENT_GO_TO);
    EXPECT_LT(std::fabs(k.target.x + field.half_length()), 0.09) << "touching the goal line";
    EXPECT_LE(std::fabs(k.target.y), field.goal_width / 2) << "between the posts";
    int kicks = 0;
    for (const auto& i : v) {
      if (i.kind != tiki_msg_INTENT_KICK) continue;
      ++kicks;
      EXPECT_DOUBLE_EQ(i.target.x, field.half_length());
      EXPECT_DOUBLE_EQ(i.target.y, 0.0);
    }
    EXPECT_EQ(kicks, 1);
  }
}

TEST(Baseline, TwoRobotsBlockTheShotLine) {
  Scene sc({-1.0, 1.0});
  auto d = decision::baseline_decider({});
  sc.command(tiki_msg_CMD_FORCE_START);
  const auto v = sc.decide(d);
  const model::Field field = model::Field::division_a();
  int blockers = 0;
  for (const auto& i : v) {
    if (i.robot_id == 0 || i.kind != tiki_msg_INTENT_GO_TO) continue;
    if (model::distance_to_segment(target(i), sc.ball(), field.our_goal()) < 0.3) ++blockers;
    EXPECT_FALSE(field.our_defense_area().grown(0.09).contains(target(i)));
  }
  EXPECT_EQ(blockers, 2);
}

TEST(Baseline, ItsKeeperKicksABallAtRestInOurDefenseAreaAway) {
  Scene sc({-5.3, -0.6});
  auto d = decision::baseline_decider({});
  sc.command(tiki_msg_CMD_FORCE_START);
  const auto v = sc.decide(d);
  const model::Field field = model::Field::division_a();
  EXPECT_EQ(of(v, 0).kind, tiki_msg_INTENT_KICK) << "the keeper, the only one allowed there";
  int kicks = 0;
  for (const auto& i : v) {
    if (i.kind == tiki_msg_INTENT_KICK) ++kicks;
    if (i.robot_id != 0) EXPECT_FALSE(field.our_defense_area().contains(target(i))) << int(i.robot_id);
  }
  EXPECT_EQ(kicks, 1);
}
