// The direct pass search: open receivers are feasible, covered ones are not, shards split the work.
#include <gtest/gtest.h>

#include <cmath>

#include "tiki/common/seq.hpp"
#include "tiki/passsearch/direct_pass.hpp"

using namespace tiki;

namespace {

dds::Sample<tiki_msg_WorldState> scene() {
  dds::Sample<tiki_msg_WorldState> w(&tiki_msg_WorldState_desc);
  w->frame_id = 42;
  w->ball.pos = {0, 0};
  auto robot = [&](bool ours, int id, double x, double y) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {x, y};
    push(ours ? w->ours : w->theirs, r);
  };
  robot(true, 0, -0.2, 0);   // passer
  robot(true, 1, 3, 2);      // open
  robot(true, 2, 3, -2);     // an opponent stands on the way
  robot(false, 0, 1.5, -1.0);
  return w;
}

}  // namespace

TEST(DirectPass, OpenReceiverIsBestAndCoveredOneIsNot) {
  auto w = scene();
  auto map = passsearch::search(*w, {});
  EXPECT_EQ(map->frame_id, 42u);
  ASSERT_TRUE(map->has_best_flat);
  EXPECT_EQ(map->best_flat.receiver_id, 1);
  EXPECT_EQ(view(map->feasible).size(), 1u);
  const auto& p = map->best_flat;
  EXPECT_LE(p.kick_speed, 6.5);
  // The ball arrives with the wanted speed after rolling the distance.
  const double d = std::hypot(3.0, 2.0);
  EXPECT_NEAR(p.kick_speed * p.receive_time - 0.5 * 0.3 * p.receive_time * p.receive_time, d, 1e-9);
  EXPECT_GT(p.margin, 0.2);
}

TEST(DirectPass, ShardsSplitTheReceivers) {
  auto w = scene();
  passsearch::Settings s;
  s.min_margin = -100;  // count every receiver
  s.shard_count = 2;
  std::size_t total = 0;
  for (std::uint16_t k = 0; k < 2; ++k) {
    s.shard = k;
    auto m = passsearch::search(*w, s);
    EXPECT_EQ(m->shard, k);
    total += view(m->feasible).size();
  }
  EXPECT_EQ(total, 2u);
}

TEST(DirectPass, ShardText) {
  std::uint16_t k = 9, n = 9;
  EXPECT_TRUE(passsearch::parse_shard("1/3", k, n));
  EXPECT_EQ(k, 1);
  EXPECT_EQ(n, 3);
  EXPECT_FALSE(passsearch::parse_shard("3/3", k, n));
  EXPECT_FALSE(passsearch::parse_shard("1-3", k, n));
  EXPECT_FALSE(passsearch::parse_shard("1/0", k, n));
  EXPECT_FALSE(passsearch::parse_shard("a/3", k, n));
}
