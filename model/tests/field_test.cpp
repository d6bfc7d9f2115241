// The field's areas and the path tests the searches use.
#include <gtest/gtest.h>

#include "tiki/model/field.hpp"

using namespace tiki::model;

TEST(Field, DivisionDefaults) {
  const auto a = Field::division_a();
  EXPECT_EQ(a.length, 12.0);
  EXPECT_EQ(a.defense_width, 3.6);
  const auto b = Field::division_b();
  EXPECT_EQ(b.width, 6.0);
  EXPECT_EQ(b.goal_width, 1.0);
  EXPECT_EQ(b.defense_depth, 1.0);
}

TEST(Field, AreasAndInside) {
  const Field f;
  EXPECT_TRUE(f.inside({5.9, 4.4}));
  EXPECT_FALSE(f.inside({6.1, 0}));
  EXPECT_TRUE(f.in_defense_area({-5.0, 1.0}));
  EXPECT_TRUE(f.in_defense_area({4.5, -1.7}));
  EXPECT_FALSE(f.in_defense_area({-4.1, 0}));
  EXPECT_TRUE(f.in_defense_area({-4.1, 0}, 0.15));
  EXPECT_EQ(f.post(true, true).y, 0.9);
}

TEST(Field, PathsThroughRectangles) {
  const Field f;
  double s0 = 0, s1 = 0;
  // From the centre towards their goal: enters their defense area after 4.2 m, leaves at 6 m.
  ASSERT_TRUE(f.their_defense_area().clip({0, 0}, {1, 0}, 10, s0, s1));
  EXPECT_NEAR(s0, 4.2, 1e-12);
  EXPECT_NEAR(s1, 6.0, 1e-12);
  EXPECT_FALSE(f.their_defense_area().clip({0, 3}, {1, 0}, 10, s0, s1));
  EXPECT_NEAR(f.exit_distance({0, 0}, {0, 1}, 100), 4.5, 1e-12);
  EXPECT_EQ(f.exit_distance({7, 0}, {1, 0}, 100), 0.0);
  EXPECT_TRUE(f.segment_enters_goal({5, 0.2}, {6.5, 0.5}, true));
  EXPECT_FALSE(f.segment_enters_goal({5, 2}, {6.5, 2.5}, true));
  EXPECT_FALSE(f.segment_enters_goal({5, 0}, {5.9, 0}, true));
}

TEST(Field, LeavingADefenseAreaIntoTheField) {
  const Field f;
  // A keeper whose team changed halves stands just inside the goal line of their area: it leaves
  // into the field (over the touch-side edge here, the nearest one facing the field), not behind
  // the goal.
  const auto theirs = f.their_defense_area().grown(0.1);
  const Vec2 out = f.out_of_defense_area(theirs, {5.9, -0.5});
  EXPECT_LT(out.x, 6.0);
  EXPECT_FALSE(theirs.contains(out));
  EXPECT_NEAR(out.y, theirs.min.y - 1e-3, 1e-9);
  // Near the field-facing side it leaves through that side; from behind the goal line, sideways.
  EXPECT_NEAR(f.out_of_defense_area(theirs, {4.3, 0.2}).x, theirs.min.x - 1e-3, 1e-9);
  EXPECT_FALSE(theirs.contains(f.out_of_defense_area(theirs, {6.05, 0.0})));
  const auto ours = f.our_defense_area();
  const Vec2 back = f.out_of_defense_area(ours, {-5.95, 0.3});
  EXPECT_GT(back.x, -6.0);
  EXPECT_NEAR(back.y, ours.max.y + 1e-3, 1e-9);
  // Outside: as it is.
  EXPECT_EQ(f.out_of_defense_area(ours, {0.0, 0.0}).x, 0.0);
}
