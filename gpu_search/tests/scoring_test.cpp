// The pass score's features as the paper defines them, checked on hand-made passes: the refraction
// angle is the angle at the receiver between where the ball comes from and the shot at their goal
// (how far the receiver must turn to redirect it: 0 straight back, pi from behind), so a
// wing-to-striker pass beats one arriving from behind the receiver; the other features are the
// receiving time, the open angle / pi, the distance to their goal / the field's diagonal and the
// margin, capped.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tiki/gpu_search/pass_search.hpp"

using namespace tiki::gpu_search;

namespace {

Vec2 unit(Vec2 v) { return v / v.norm(); }

}  // namespace

TEST(PassScore, AWingPassTheStrikerCanRedirectBeatsAPassFromBehindOnRefraction) {
  PassSearchInput in;  // Division A, nobody in the way
  const Vec2 striker{3.8, 0.3};  // in front of their defense area
  const Vec2 wing{3.0, 3.5}, behind{1.0, 0.3};
  const Features from_wing = features_at(in, striker, unit(striker - wing), 1.0, 3.0);
  const Features from_behind = features_at(in, striker, unit(striker - behind), 1.0, 3.0);
  // The angle between the incoming line (striker to passer) and the shot line (striker to goal).
  const Vec2 shot = Vec2{6.0, 0.0} - striker;
  const auto angle = [&](Vec2 passer) {
    const Vec2 back = passer - striker;
    return std::acos(back.dot(shot) / (back.norm() * shot.norm())) / std::numbers::pi;
  };
  EXPECT_NEAR(from_wing.refraction, angle(wing), 1e-12);
  EXPECT_NEAR(from_behind.refraction, angle(behind), 1e-12);
  EXPECT_LT(from_wing.refraction, 0.7);     // about 112 degrees: a redirect
  EXPECT_GT(from_behind.refraction, 0.95);  // about 172 degrees: the ball at the striker's back
  EXPECT_LT(from_wing.refraction, from_behind.refraction);
  // Everything else equal, the wing pass scores better, by the refraction term.
  const Weights w;
  EXPECT_NEAR(score_of(w, from_wing) - score_of(w, from_behind),
              w.refraction * (from_behind.refraction - from_wing.refraction), 1e-12);
  EXPECT_GT(score_of(w, from_wing), score_of(w, from_behind));
  // A lay-off from nearer the goal turns less still; straight back at the goal is 0.
  EXPECT_LT(features_at(in, striker, unit(striker - Vec2{5.0, 2.5}), 1.0, 3.0).refraction, from_wing.refraction);
  EXPECT_NEAR(features_at(in, {3.0, 0.0}, {-1.0, 0.0}, 1.0, 3.0).refraction, 0.0, 1e-12);
}

TEST(PassScore, TheOtherFeaturesAreNormalisedAsThePaperSays) {
  PassSearchInput in;
  in.margin_cap = 2.0;
  const Vec2 p{3.0, 0.0};
  const Features f = features_at(in, p, {1.0, 0.0}, 1.25, 10.0);
  EXPECT_EQ(f.time, 1.25);                                   // seconds, as they are
  EXPECT_NEAR(f.goal_distance, 3.0 / std::hypot(12.0, 9.0), 1e-12);  // / the field's diagonal
  EXPECT_NEAR(f.shot_angle, 2 * std::atan(0.9 / 3.0) / std::numbers::pi, 1e-12);  // open mouth / pi
  EXPECT_EQ(f.margin, 2.0);                                  // capped
  EXPECT_NEAR(features_at(in, p, {1.0, 0.0}, 1.25, 1.5).margin, 0.25, 1e-12);
  // An opponent on the shot line closes part of the mouth.
  in.theirs.push_back({1, {4.0, 0.0}, {0, 0}, false});
  EXPECT_LT(features_at(in, p, {1.0, 0.0}, 1.25, 10.0).shot_angle, f.shot_angle);
}
