// The shared physics file, the vision's ball models, and the field from geometry.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "files.hpp"
#include "tiki/common/config.hpp"
#include "tiki/common/physics.hpp"

using namespace tiki;

// The shipped file is what the declarations make: regenerate it with
// `deploy/config-files.sh --update` when a parameter changes.
TEST(Physics, TheShippedFileIsTheDeclarations) {
  std::ifstream in(default_physics_path());
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(shipped, physics_file_text());
  const Physics p = load_physics();
  const model::BallParams b;
  const model::RobotParams r;
  EXPECT_DOUBLE_EQ(p.ball.acc_slide, b.acc_slide);
  EXPECT_DOUBLE_EQ(p.ball.acc_roll, b.acc_roll);
  EXPECT_NEAR(p.ball.k_switch, b.k_switch, 1e-15);
  EXPECT_DOUBLE_EQ(p.ball.chip_damping_z, b.chip_damping_z);
  EXPECT_DOUBLE_EQ(p.ours.max_speed, r.max_speed);
  EXPECT_DOUBLE_EQ(p.theirs.reaction_time, r.reaction_time);
}

TEST(Physics, OverridesAndStrictness) {
  auto f = test::write_temp_file("ball:\n  acc_roll: 0.4\ntheirs:\n  max_speed: 3.5\n");
  const Physics p = load_physics(f);
  EXPECT_DOUBLE_EQ(p.ball.acc_roll, 0.4);
  EXPECT_DOUBLE_EQ(p.theirs.max_speed, 3.5);
  EXPECT_DOUBLE_EQ(p.ours.max_speed, 3.0);
  std::remove(f.c_str());
  for (const char* bad : {"ball:\n  acc_rol: 0.4\n", "robots:\n  x: 1\n", "ours:\n  max_speed: fast\n",
                          "ours:\n  max_speed: -1\n", "ball:\n  k_switch: 1.5\n"}) {
    f = test::write_temp_file(bad);
    EXPECT_THROW(load_physics(f), ConfigError) << bad;
    std::remove(f.c_str());
  }
  EXPECT_THROW(load_physics("/nonexistent.yaml"), ConfigError);
}

// One robot spec per class, and a robot of ours built differently: its section holds only what
// differs, the rest is the class's; a dribbler that does not fit the body is refused.
TEST(Physics, ARobotOfOursMayDifferFromItsClass) {
  auto f = test::write_temp_file("ours:\n  center_to_dribbler: 0.07\nours_3:\n  center_to_dribbler: 0.08\n"
                                 "  kick_flat_max: 5\n");
  const Physics p = load_physics(f);
  std::remove(f.c_str());
  EXPECT_DOUBLE_EQ(p.our_robot(3).center_to_dribbler, 0.08);
  EXPECT_DOUBLE_EQ(p.our_robot(3).kick_flat_max, 5.0);
  EXPECT_DOUBLE_EQ(p.our_robot(3).max_speed, p.ours.max_speed);
  EXPECT_DOUBLE_EQ(p.our_robot(2).center_to_dribbler, 0.07);
  EXPECT_DOUBLE_EQ(p.ours.ball_at_dribbler(p.ball.radius), 0.07 + p.ball.radius);
  EXPECT_DOUBLE_EQ(p.theirs.center_to_dribbler, model::RobotParams{}.center_to_dribbler);
  for (const char* bad : {"ours_16:\n  radius: 0.1\n", "ours_x:\n  radius: 0.1\n", "ours_3:\n  kick: 1\n",
                          "ours:\n  center_to_dribbler: 0.1\n", "ours_2:\n  dribbler_width: 0.15\n",
                          "theirs:\n  kick_chip_max: 0\n"}) {
    f = test::write_temp_file(bad);
    EXPECT_THROW(load_physics(f), ConfigError) << bad;
    std::remove(f.c_str());
  }
}

TEST(Physics, VisionBallModelsReplaceTheConfiguredOnes) {
  model::BallParams b;
  tiki_msg_BallModels m{};
  m.has_straight_two_phase = true;  // grSim sends these (negative: decelerations)
  m.acc_slide = -14;
  m.acc_roll = -0.7;
  m.k_switch = 0.7;
  m.has_chip_fixed_loss = true;
  m.damping_xy_first_hop = 0.6;
  m.damping_xy_other_hops = 0.96;
  m.damping_z = 0.42;
  apply_ball_models(b, m);
  EXPECT_DOUBLE_EQ(b.acc_slide, 14);
  EXPECT_DOUBLE_EQ(b.acc_roll, 0.7);
  EXPECT_DOUBLE_EQ(b.k_switch, 0.7);
  EXPECT_DOUBLE_EQ(b.chip_damping_z, 0.42);
  // Nonsense is ignored.
  m.k_switch = 3;
  m.damping_z = 1.5;
  apply_ball_models(b, m);
  EXPECT_DOUBLE_EQ(b.k_switch, 0.7);
  EXPECT_DOUBLE_EQ(b.chip_damping_z, 0.42);
}

TEST(Physics, FieldFromGeometry) {
  tiki_msg_FieldGeometry g{};
  g.field_length = 9;
  g.field_width = 6;
  g.goal_width = 1;
  g.penalty_area_depth = 1;
  g.penalty_area_width = 2;
  const auto f = field_from(g);
  EXPECT_EQ(f.length, 9);
  EXPECT_EQ(f.defense_width, 2);
  EXPECT_EQ(f.goal_depth, 0.18);  // not sent: the division's
}
