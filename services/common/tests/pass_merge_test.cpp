// Merging pass-search shards: the best over the shards of the newest frame; a missing shard only
// removes its share; older frames are dropped.
#include <gtest/gtest.h>

#include "tiki/common/pass_merge.hpp"

using tiki::PassMapMerger;

namespace {
tiki_msg_PassMap shard(std::uint16_t k, std::uint64_t frame, double flat_score, bool chip = false) {
  tiki_msg_PassMap m{};
  m.shard = k;
  m.shard_count = 3;
  m.frame_id = frame;
  m.has_best_flat = true;
  m.best_flat.score = flat_score;
  m.best_flat.receiver_id = static_cast<std::uint8_t>(k);
  m.has_best_chip = chip;
  m.best_chip.score = flat_score - 1;
  return m;
}
}  // namespace

TEST(PassMerge, BestOfTheNewestFrameWithMissingShards) {
  PassMapMerger m;
  EXPECT_FALSE(m.merged());
  m.add(shard(0, 10, 1.0));
  m.add(shard(1, 10, 3.0, true));
  auto r = m.merged();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->shards, 2);  // shard 2 is missing: its share is simply not there
  EXPECT_EQ(r->shard_count, 3);
  EXPECT_EQ(r->best_flat->receiver_id, 1);
  ASSERT_TRUE(r->best_chip);
  EXPECT_DOUBLE_EQ(r->best_chip->score, 2.0);
  // A newer frame replaces the old one; a late shard of the old frame is dropped.
  m.add(shard(2, 11, 0.5));
  m.add(shard(1, 10, 9.0));
  r = m.merged();
  EXPECT_EQ(r->frame_id, 11u);
  EXPECT_EQ(r->shards, 1);
  EXPECT_EQ(r->best_flat->receiver_id, 2);
  EXPECT_FALSE(r->best_chip);
}
