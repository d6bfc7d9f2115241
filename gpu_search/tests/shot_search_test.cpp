// Shot search: an empty goal is open post to post; a keeper in the middle leaves the corners; a
// wall of defenders closes it; a shot too slow to arrive is no shot.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tiki/gpu_search/shot_search.hpp"

using namespace tiki::gpu_search;

namespace {
ShotInput shot_from(Vec2 origin) {
  ShotInput in;
  in.origin = origin;
  in.kick_speed = 6.0;
  in.rays = 33;
  return in;
}
}  // namespace

TEST(ShotSearch, EmptyGoalIsOpenPostToPost) {
  auto in = shot_from({3.0, 0.0});
  const auto r = shot_search(in);
  ASSERT_TRUE(r.found);
  // The whole mouth (1.8 m less a ball on each side) seen from 3 m.
  const double half = 0.9 - in.ball.radius;
  EXPECT_NEAR(r.open_angle, 2 * std::atan(half / 3.0), 1e-9);
  EXPECT_NEAR(r.target.y, 0.0, 1e-9);
  EXPECT_EQ(r.margin, 1e9);
}

TEST(ShotSearch, KeeperInTheMiddleLeavesACorner) {
  auto in = shot_from({3.0, 0.5});
  in.theirs.push_back({0, {5.8, 0.0}, {0, 0}, true});
  const auto r = shot_search(in);
  ASSERT_TRUE(r.found);
  EXPECT_GT(std::abs(r.target.y), 0.4);  // a corner, not the keeper
  EXPECT_GT(r.margin, 0);
  // The middle rays are the keeper's.
  EXPECT_LT(r.ray_margin[16], 0);
  // Not a keeper: it may not enter the defense area, so it takes fewer rays.
  in.theirs[0].keeper = false;
  const auto outside = shot_search(in);
  EXPECT_GE(outside.open_angle, r.open_angle);
}

// Rays searched in parts (the shards of shot/map) and put together give the same result.
TEST(ShotSearch, FromRaysSearchedElsewhereAsFromTheWholeSearch) {
  auto in = shot_from({3.0, 0.5});
  in.theirs.push_back({0, {5.8, 0.0}, {0, 0}, true});
  const auto whole = shot_search(in);
  const auto again = shot_from_rays(in, whole.ray_margin);
  EXPECT_EQ(again.found, whole.found);
  EXPECT_EQ(again.target.y, whole.target.y);
  EXPECT_EQ(again.open_angle, whole.open_angle);
  EXPECT_EQ(again.margin, whole.margin);
  EXPECT_FALSE(shot_from_rays(in, {}).found);
}

TEST(ShotSearch, AWallClosesTheGoalAndASlowBallIsNoShot) {
  auto in = shot_from({2.0, 0.0});
  for (int i = 0; i < 5; ++i) in.theirs.push_back({i, {2.6, -0.4 + 0.2 * i}, {0, 0}, false});
  EXPECT_FALSE(shot_search(in).found);
  auto slow = shot_from({-5.0, 0.0});
  slow.kick_speed = 2.0;  // rolls about 7 m: stops short of a goal 11 m away
  const auto r = shot_search(slow);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.ray_margin[0], -1e9);
}

TEST(ShotSearch, BadInputIsRefused) {
  auto in = shot_from({3.0, 0.0});
  in.theirs.push_back({1, {std::nan(""), 0.0}, {}, true});
  EXPECT_THROW(shot_search(in), std::invalid_argument);
  in = shot_from({3.0, 0.0});
  in.kick_speed = 0;
  EXPECT_THROW(shot_search(in), std::invalid_argument);
}
