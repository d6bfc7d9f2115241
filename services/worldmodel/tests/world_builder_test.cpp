// World building from camera frames: cycles, fusion of overlapping cameras, our frame, losing objects.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tiki/common/seq.hpp"
#include "tiki/worldmodel/world_builder.hpp"
#include "vision_frame.hpp"

using namespace tiki;
using test::Frame;

namespace {

worldmodel::Settings settings(tiki_msg_TeamColor ours, bool defend_positive_x) {
  worldmodel::Settings s;
  s.our_color = ours;
  s.default_defend_positive_x = defend_positive_x;
  return s;
}

}  // namespace

TEST(WorldBuilder, PublishesOncePerCycleOfLiveCameras) {
  worldmodel::WorldBuilder w({});
  EXPECT_TRUE(w.add_frame(*Frame(0, 1.000).s));   // the only camera known so far
  w.build(0);
  EXPECT_FALSE(w.add_frame(*Frame(1, 1.004).s));  // camera 0 has not sent again
  EXPECT_TRUE(w.add_frame(*Frame(0, 1.016).s));
  w.build(0);
  EXPECT_FALSE(w.add_frame(*Frame(0, 1.032).s));  // camera 1 is live and has not sent
  EXPECT_TRUE(w.add_frame(*Frame(1, 1.036).s));
  w.build(0);
  // Camera 1 falls silent: after the timeout, camera 0 alone completes a cycle.
  EXPECT_TRUE(w.add_frame(*Frame(0, 1.250).s));
}

TEST(WorldBuilder, FusesOverlappingCamerasAndSplitsTeams) {
  worldmodel::WorldBuilder w(settings(tiki_msg_TEAM_YELLOW, false));
  w.add_frame(*Frame(0, 2.0).robot(true, 3, 1.00, 0.0, 0.1).robot(false, 4, -2.0, 1.0, 0).ball(0.5, 0.5));
  w.add_frame(*Frame(1, 2.001).robot(true, 3, 1.02, 0.0, 0.1).ball(0.51, 0.5));
  auto s = w.build(0);
  ASSERT_EQ(view(s->ours).size(), 1u);    // we are yellow
  ASSERT_EQ(view(s->theirs).size(), 1u);
  EXPECT_EQ(view(s->ours)[0].id, 4);
  EXPECT_NEAR(view(s->theirs)[0].pos.x, 1.01, 2e-3);
  EXPECT_NEAR(s->ball.pos.x, 0.505, 2e-3);
  EXPECT_TRUE(s->ball.visible);
  EXPECT_EQ(s->frame_id, 1u);
}

TEST(WorldBuilder, MirrorsWhenWeDefendPositiveX) {
  worldmodel::WorldBuilder w(settings(tiki_msg_TEAM_BLUE, true));
  w.add_frame(*Frame(0, 1.0).robot(true, 0, 4.0, 1.0, 0.0).ball(-1.0, 2.0));
  auto s = w.build(0);
  EXPECT_TRUE(s->flipped);
  ASSERT_EQ(view(s->ours).size(), 1u);
  EXPECT_DOUBLE_EQ(view(s->ours)[0].pos.x, -4.0);
  EXPECT_DOUBLE_EQ(view(s->ours)[0].pos.y, -1.0);
  EXPECT_NEAR(std::abs(view(s->ours)[0].orientation), std::numbers::pi, 1e-9);
  EXPECT_DOUBLE_EQ(s->ball.pos.x, 1.0);
  // The referee overrides the configured half.
  tiki_msg_RefereeState r{};
  r.we_defend_positive_x = false;
  w.set_referee(r);
  w.add_frame(*Frame(0, 1.016).robot(true, 0, 4.0, 1.0, 0.0));
  EXPECT_FALSE(w.build(0)->flipped);
}

TEST(WorldBuilder, LostRobotsAreKeptBrieflyThenDropped) {
  worldmodel::WorldBuilder w(settings(tiki_msg_TEAM_BLUE, false));
  w.add_frame(*Frame(0, 1.0).robot(true, 2, 0.0, 0.0, 0.0));
  w.build(0);
  w.add_frame(*Frame(0, 1.3));
  auto s = w.build(0);
  ASSERT_EQ(view(s->ours).size(), 1u);
  EXPECT_FALSE(view(s->ours)[0].visible);
  w.add_frame(*Frame(0, 1.7));
  EXPECT_TRUE(view(w.build(0)->ours).empty());
}

// The vision's ball models replace the configured ball's, the chip's dampings on their own too.
TEST(WorldBuilder, TakesTheVisionsBallModelsChipDampingsIncluded) {
  worldmodel::WorldBuilder w({});
  dds::Sample<tiki_msg_FieldGeometry> g{&tiki_msg_FieldGeometry_desc};
  EXPECT_FALSE(w.set_geometry(*g));  // no models sent: the configured ball stays
  g->ball_models.has_chip_fixed_loss = true;
  g->ball_models.damping_xy_first_hop = 0.6;
  g->ball_models.damping_xy_other_hops = 0.9;
  g->ball_models.damping_z = 0.4;
  EXPECT_TRUE(w.set_geometry(*g));
  EXPECT_DOUBLE_EQ(w.ball_params().chip_damping_xy_first, 0.6);
  EXPECT_DOUBLE_EQ(w.ball_params().chip_damping_z, 0.4);
  EXPECT_DOUBLE_EQ(w.ball_params().acc_roll, model::BallParams{}.acc_roll);
  EXPECT_FALSE(w.set_geometry(*g));  // the same models again: nothing changed
  g->ball_models.has_straight_two_phase = true;
  g->ball_models.acc_slide = -4.0;
  g->ball_models.acc_roll = -0.35;
  g->ball_models.k_switch = 0.6;
  EXPECT_TRUE(w.set_geometry(*g));
  EXPECT_DOUBLE_EQ(w.ball_params().acc_roll, 0.35);
  EXPECT_DOUBLE_EQ(w.ball_params().chip_damping_xy_first, 0.6);
}
