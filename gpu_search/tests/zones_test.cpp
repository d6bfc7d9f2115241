// The four running zones follow the ball, stay in the field and out of both defense areas, keep
// their numbering (I, II near; III, IV before their goal; odd zones left) and a minimum depth
// with the ball deep in their half.
#include <gtest/gtest.h>

#include "tiki/gpu_search/zones.hpp"

using namespace tiki::gpu_search;
using tiki::model::Field;
using tiki::model::RectT;
using tiki::model::Vec2;

namespace {

bool overlaps(const RectT<double>& a, const RectT<double>& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

void expect_in_field_and_out_of_defense(const std::array<RectT<double>, kZones>& zones, const Field& f,
                                        const ZoneLayout& l, Vec2 ball) {
  for (int z = 0; z < kZones; ++z) {
    const auto& r = zones[static_cast<std::size_t>(z)];
    EXPECT_LT(r.min.x, r.max.x) << "zone " << z << " ball " << ball.x;
    EXPECT_LT(r.min.y, r.max.y) << "zone " << z;
    EXPECT_TRUE(f.playing_area().contains(r.min) && f.playing_area().contains(r.max)) << "zone " << z;
    EXPECT_GE(r.min.y, -f.half_width() + l.margin - 1e-9);
    EXPECT_LE(r.max.y, f.half_width() - l.margin + 1e-9);
    EXPECT_FALSE(overlaps(r, f.their_defense_area().grown(l.margin - 1e-9))) << "zone " << z << " ball " << ball.x;
    EXPECT_FALSE(overlaps(r, f.our_defense_area().grown(l.margin - 1e-9))) << "zone " << z << " ball " << ball.x;
    EXPECT_GE(r.max.x - r.min.x, l.min_depth - 1e-9) << "zone " << z << " ball " << ball.x;
  }
}

}  // namespace

TEST(Zones, FollowTheBallAndStayInTheField) {
  const ZoneLayout l;
  for (const Field& f : {Field::division_a(), Field::division_b()}) {
    const auto back = zones_for({-3.0, 0.0}, f, l);
    const auto forward = zones_for({-2.0, 1.0}, f, l);
    // The near row starts ahead of the ball and moves with it; the far row stays before their goal.
    EXPECT_NEAR(back[0].min.x, -3.0 + l.ahead, 1e-9);
    EXPECT_NEAR(forward[0].min.x - back[0].min.x, 1.0, 1e-9);
    EXPECT_NEAR(forward[1].max.x - back[1].max.x, 1.0, 1e-9);
    EXPECT_NEAR(back[2].max.x, f.half_length() - f.defense_depth - l.margin, 1e-9);
    // Numbering: I and III left (+y), II and IV right; III and IV nearer their goal.
    for (const auto& z : {back, forward}) {
      EXPECT_GE(z[0].min.y, 0.0);
      EXPECT_LE(z[1].max.y, 0.0);
      EXPECT_GE(z[2].min.y, 0.0);
      EXPECT_LE(z[3].max.y, 0.0);
      EXPECT_GT(z[2].min.x, z[0].min.x);
      EXPECT_GE(z[2].min.x, z[0].max.x - 1e-9);
    }
    for (double x = -f.half_length(); x <= f.half_length(); x += 0.25) {
      for (double y : {-f.half_width(), 0.0, 2.0}) {
        const Vec2 ball{x, y};
        expect_in_field_and_out_of_defense(zones_for(ball, f, l), f, l, ball);
      }
    }
  }
}

TEST(Zones, DeepInTheirHalfTheRowsShrinkTowardTheGoalButKeepTheirDepth) {
  const ZoneLayout l;
  const Field f;
  const double x_end = f.half_length() - f.defense_depth - l.margin;
  const auto mid = zones_for({0.5, 0.0}, f, l);
  const auto deep = zones_for({3.5, 0.0}, f, l);
  // Ball at 0.5: 3 m from the near row's start to the far row's end, shared in the depths' ratio.
  EXPECT_NEAR(mid[0].min.x, 1.0, 1e-9);
  EXPECT_NEAR(mid[0].max.x, 1.0 + 3.0 * l.near_depth / (l.near_depth + l.far_depth), 1e-9);
  EXPECT_NEAR(mid[0].max.x, mid[2].min.x, 1e-9);
  // Deeper than the rows' minimum allows: both rows the minimum, ending at the far row's end.
  EXPECT_NEAR(deep[2].max.x, x_end, 1e-9);
  EXPECT_NEAR(deep[2].max.x - deep[2].min.x, l.min_depth, 1e-9);
  EXPECT_NEAR(deep[0].max.x - deep[0].min.x, l.min_depth, 1e-9);
  EXPECT_NEAR(deep[0].min.x, x_end - 2 * l.min_depth, 1e-9);
}
