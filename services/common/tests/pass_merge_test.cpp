// Merging pass-search shards: the best over the shards of the newest frame; a missing shard only
// removes its share; older frames are dropped; the shards' feasible passes are kept, best first.
#include <gtest/gtest.h>

#include "tiki/common/pass_merge.hpp"
#include "tiki/common/seq.hpp"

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

namespace {
// A shard whose feasible list holds these scores (as a shard sends them: best first).
tiki_msg_PassMap with_feasible(std::uint16_t k, std::uint64_t frame, const std::vector<double>& scores) {
  tiki_msg_PassMap m = shard(k, frame, scores.empty() ? 0.0 : scores.front());
  for (std::size_t i = 0; i < scores.size(); ++i) {
    tiki_msg_PassCandidate c{};
    c.score = scores[i];
    c.receiver_id = static_cast<std::uint8_t>(k);
    c.kick_speed = static_cast<double>(i);  // which of the shard's passes
    tiki::push(m.feasible, c);
  }
  return m;
}
void release(tiki_msg_PassMap& m) {
  dds_free(m.feasible._buffer);
  m.feasible = {};
}
}  // namespace

TEST(PassMerge, KeepsEveryShardsFeasiblePassesBestFirst) {
  PassMapMerger m;
  auto a = with_feasible(0, 10, {5.0, 2.0, 1.0});
  auto b = with_feasible(1, 10, {4.0, 2.0});
  m.add(a);
  m.add(b);
  release(a);  // the merger keeps its own copy once the samples are gone
  release(b);
  auto r = m.merged();
  ASSERT_TRUE(r);
  ASSERT_EQ(r->feasible.size(), 5u);
  const double want[] = {5.0, 4.0, 2.0, 2.0, 1.0};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(r->feasible[i].score, want[i]) << i;
  EXPECT_EQ(r->feasible[2].receiver_id, 0);  // a tie keeps the shards' order
  EXPECT_EQ(r->feasible[3].receiver_id, 1);
  // A shard answering again replaces its list; a newer frame drops the old frame's passes.
  auto b2 = with_feasible(1, 10, {9.0});
  m.add(b2);
  release(b2);
  r = m.merged();
  ASSERT_EQ(r->feasible.size(), 4u);
  EXPECT_DOUBLE_EQ(r->feasible[0].score, 9.0);
  auto c = with_feasible(2, 11, {0.5});
  m.add(c);
  release(c);
  r = m.merged();
  ASSERT_EQ(r->feasible.size(), 1u);
  EXPECT_EQ(r->feasible[0].receiver_id, 2);
}

TEST(PassMerge, FeasiblePassesAreBoundedLikeAShardsList) {
  PassMapMerger m;
  std::vector<double> scores(PassMapMerger::kMaxFeasible);
  for (std::size_t i = 0; i < scores.size(); ++i) scores[i] = 1000.0 - static_cast<double>(i);
  auto a = with_feasible(0, 3, scores);
  for (double& s : scores) s -= 0.5;  // interleaved with shard 0's
  auto b = with_feasible(1, 3, scores);
  m.add(a);
  m.add(b);
  release(a);
  release(b);
  const auto r = m.merged();
  ASSERT_TRUE(r);
  ASSERT_EQ(r->feasible.size(), PassMapMerger::kMaxFeasible);
  EXPECT_DOUBLE_EQ(r->feasible.front().score, 1000.0);
  EXPECT_DOUBLE_EQ(r->feasible.back().score, 1000.0 - 127.5);  // the best 256 of 512
  for (std::size_t i = 1; i < r->feasible.size(); ++i)
    EXPECT_GE(r->feasible[i - 1].score, r->feasible[i].score);
}
