// shot/map and run/map shards put together as the decider reads them.
#include <gtest/gtest.h>

#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/decision/maps.hpp"

namespace tiki::decision {
namespace {

dds::Sample<tiki_msg_ShotMap> shot(std::uint16_t shard, std::uint16_t count, std::uint64_t frame,
                                   std::uint16_t first, std::vector<double> margins, std::uint16_t rays = 8) {
  dds::Sample<tiki_msg_ShotMap> m(&tiki_msg_ShotMap_desc);
  m->shard = shard;
  m->shard_count = count;
  m->frame_id = frame;
  m->origin = {1.0, 0.5};
  m->kick_speed = 6.0;
  m->rays = rays;
  m->ray_first = first;
  for (double v : margins) push(m->ray_margin, v);
  return m;
}

TEST(ShotMapMerger, PutsShardsTogetherAndAMissingShardsRaysAreUnsafe) {
  ShotMapMerger mm;
  EXPECT_FALSE(mm.merged());
  EXPECT_TRUE(mm.add(*shot(0, 2, 5, 0, {1, 1, 1, 1})));
  auto m = mm.merged();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->shards, 1);
  EXPECT_EQ(m->shard_count, 2);
  ASSERT_EQ(m->margin.size(), 8u);
  EXPECT_EQ(m->margin[0], 1);
  EXPECT_EQ(m->margin[7], kUnsafeRay);
  EXPECT_TRUE(mm.add(*shot(1, 2, 5, 4, {2, 2, 2, 2})));
  m = mm.merged();
  EXPECT_EQ(m->shards, 2);
  EXPECT_EQ(m->margin[7], 2);
  // An older frame's shard is late; a newer frame starts over.
  EXPECT_TRUE(mm.add(*shot(1, 2, 4, 4, {3, 3, 3, 3})));
  EXPECT_EQ(mm.merged()->margin[7], 2);
  EXPECT_TRUE(mm.add(*shot(1, 2, 6, 4, {3, 3, 3, 3})));
  m = mm.merged();
  EXPECT_EQ(m->frame_id, 6u);
  EXPECT_EQ(m->shards, 1);
  EXPECT_EQ(m->margin[0], kUnsafeRay);
}

TEST(ShotMapMerger, RefusesWhatNoSearchSends) {
  ShotMapMerger mm;
  EXPECT_FALSE(mm.add(*shot(0, 1, 5, 6, {1, 1, 1, 1})));  // past the last ray
  EXPECT_FALSE(mm.add(*shot(2, 1, 5, 0, {1})));           // shard out of range
  auto nan = shot(0, 1, 5, 0, {1});
  nan->origin.x = std::nan("");
  EXPECT_FALSE(mm.add(*nan));
  EXPECT_FALSE(mm.merged());
}

TEST(RunMapMerger, ZonesFromEveryShardByIndex) {
  RunMapMerger mm;
  auto make = [](std::uint16_t shard, std::uint64_t frame, std::uint8_t index) {
    dds::Sample<tiki_msg_RunMap> m(&tiki_msg_RunMap_desc);
    m->shard = shard;
    m->shard_count = 2;
    m->frame_id = frame;
    m->ball = {0, 0};
    tiki_msg_RunZone z{};
    z.index = index;
    z.area = {{1, 1}, {1.2, 1.1}};
    z.nx = 3;
    z.ny = 2;
    z.step = 0.1;
    z.best = {1.2, 1.1};
    z.best_score = 5;
    push(m->zones, z);
    for (int i = 0; i < 6; ++i) push(m->zones._buffer[0].scores, static_cast<float>(i));
    return m;
  };
  EXPECT_TRUE(mm.add(*make(0, 3, 0)));
  EXPECT_TRUE(mm.add(*make(1, 3, 3)));
  auto m = mm.merged();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->shards, 2);
  ASSERT_TRUE(m->zones[0] && m->zones[3]);
  EXPECT_FALSE(m->zones[1]);
  EXPECT_EQ(*m->zones[3]->score_at({1.1, 1.1}), 4.0);
  EXPECT_FALSE(m->zones[3]->score_at({3, 3}));
  auto bad = make(0, 4, 7);  // no zone 8
  EXPECT_FALSE(mm.add(*bad));
}

}  // namespace
}  // namespace tiki::decision
