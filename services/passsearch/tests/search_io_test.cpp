// The pass-search service's conversions: shards cover the circle once, a world state becomes the
// input, and an open teammate comes out as the best flat pass of the pass/map.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tiki/common/seq.hpp"
#include "tiki/passsearch/search_io.hpp"

using namespace tiki;
namespace gs = tiki::gpu_search;

TEST(PassSearchService, ShardsSplitTheDirectionsExactlyOnce) {
  const gs::Grid full;
  for (int shards : {1, 2, 3, 5}) {
    const auto n = static_cast<std::uint16_t>(shards);
    std::set<long> seen;
    int total = 0;
    for (int k = 0; k < shards; ++k) {
      const auto g = passsearch::shard_grid(full, {static_cast<std::uint16_t>(k), n});
      total += g.directions;
      for (int d = 0; d < g.directions; ++d) seen.insert(std::lround(g.direction(d) * 1e6));
    }
    EXPECT_EQ(total, full.directions) << n;
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(full.directions)) << n;
  }
  passsearch::Shard s;
  EXPECT_TRUE(passsearch::parse_shard("1/3", s));
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
  EXPECT_FALSE(passsearch::parse_shard("3/3", s));
  EXPECT_FALSE(passsearch::parse_shard("x/3", s));
}

TEST(PassSearchService, OpenTeammateIsTheBestFlatPass) {
  dds::Sample<tiki_msg_WorldState> w(&tiki_msg_WorldState_desc);
  w->frame_id = 7;
  w->ball.pos = {0, 0};
  w->ball.confidence = 1;
  auto robot = [&](bool ours, int id, double x, double y) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {x, y};
    push(ours ? w->ours : w->theirs, r);
  };
  robot(true, 0, -0.15, 0);  // the passer, behind the ball
  robot(true, 3, 2.5, 1.5);  // open
  robot(false, 1, -3.0, -3.0);
  gs::PassSearchInput in;
  ASSERT_TRUE(passsearch::make_input(*w, 0, 1, in));
  EXPECT_EQ(in.passer_id, 0);
  EXPECT_TRUE(in.ours[0].keeper);
  in.grid.directions = 64;
  in.grid.speeds = 24;
  auto backend = gs::make_cpu_backend(1);
  gs::PassSearchResult r;
  backend->search(in, r);
  const auto m = passsearch::to_pass_map(r, *w, {0, 1}, backend->name(), 16);
  EXPECT_EQ(m->frame_id, 7u);
  ASSERT_TRUE(m->has_best_flat);
  EXPECT_EQ(m->best_flat.receiver_id, 3);
  EXPECT_LE(view(m->feasible).size(), 16u);
  EXPECT_GT(view(m->feasible).size(), 0u);
  for (std::size_t i = 1; i < view(m->feasible).size(); ++i) {
    EXPECT_GE(view(m->feasible)[i - 1].score, view(m->feasible)[i].score);
  }
}
