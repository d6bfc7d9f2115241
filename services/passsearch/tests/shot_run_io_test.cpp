// shot/map and run/map of the shards: the ray blocks tile the mouth and put together give the
// whole shot search's answer; the zones are split among the shards once; each zone of run/map has
// the layout's area, a grid within run/map's limit and the grid's best point as its best.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/passsearch/shot_run_io.hpp"

using namespace tiki;
namespace gs = tiki::gpu_search;

namespace {

// The ball 3.5 m before their goal, their keeper and three defenders in front of their goal.
dds::Sample<tiki_msg_WorldState> world() {
  dds::Sample<tiki_msg_WorldState> w(&tiki_msg_WorldState_desc);
  w->frame_id = 11;
  w->t_state = 5.0;
  w->t_capture = 4.99;
  w->ball.pos = {2.5, 0.6};
  w->ball.confidence = 1;
  const auto robot = [&](bool ours, int id, double x, double y) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {x, y};
    push(ours ? w->ours : w->theirs, r);
  };
  robot(true, 0, 2.35, 0.6);
  robot(true, 2, 3.0, -2.0);
  robot(false, 0, 5.8, 0.1);  // keeper
  robot(false, 1, 3.6, 0.3);
  robot(false, 2, 3.0, 2.5);
  robot(false, 3, 2.2, -1.0);
  return w;
}

gs::PassSearchInput pass_input(const tiki_msg_WorldState& w) {
  gs::PassSearchInput in;
  EXPECT_TRUE(passsearch::make_input(w, 0, 0, in));
  return in;
}

}  // namespace

TEST(ShotRunShards, RayBlocksTileTheMouthAndGiveTheWholeShot) {
  const auto w = world();
  const auto pass = pass_input(*w);
  auto backend = gs::make_cpu_backend(2);
  for (int rays : {32, 33, 64}) {
    gs::ShotInput whole_in;
    passsearch::make_shot_input(pass, whole_in);
    whole_in.rays = rays;
    const gs::ShotResult whole = gs::shot_search(whole_in);
    ASSERT_EQ(whole.ray_margin.size(), static_cast<std::size_t>(rays));
    for (int n : {1, 2, 3, 5}) {
      std::vector<double> margins;
      for (int k = 0; k < n; ++k) {
        const passsearch::Shard sh{static_cast<std::uint16_t>(k), static_cast<std::uint16_t>(n)};
        const auto block = passsearch::shard_rays(rays, sh);
        ASSERT_EQ(block.first, static_cast<int>(margins.size())) << "blocks not contiguous";
        gs::ShotInput in = whole_in;
        in.ray_first = block.first;
        in.ray_count = block.count;
        const auto part = backend->shot_search(in);
        const auto m = passsearch::to_shot_map(part, in, *w, sh, backend->name(), 1e-3);
        EXPECT_EQ(m->frame_id, 11u);
        EXPECT_EQ(m->shard, k);
        EXPECT_EQ(m->shard_count, n);
        EXPECT_EQ(m->rays, rays);
        EXPECT_EQ(m->ray_first, block.first);
        EXPECT_EQ(m->origin.x, 2.5);
        EXPECT_EQ(m->kick_speed, whole_in.kick_speed);
        for (double d : view(m->ray_margin)) margins.push_back(d);
      }
      ASSERT_EQ(margins.size(), static_cast<std::size_t>(rays)) << n << " shards";
      for (int i = 0; i < rays; ++i) EXPECT_DOUBLE_EQ(margins[static_cast<std::size_t>(i)], whole.ray_margin[static_cast<std::size_t>(i)]);
      const gs::ShotResult merged = gs::shot_from_rays(whole_in, margins);
      EXPECT_EQ(merged.found, whole.found);
      EXPECT_EQ(merged.target.y, whole.target.y);
      EXPECT_EQ(merged.open_angle, whole.open_angle);
      EXPECT_EQ(merged.margin, whole.margin);
    }
    // The scene leaves an open corner and closes the middle: a real test of the merge.
    EXPECT_TRUE(whole.found);
    EXPECT_LT(*std::min_element(whole.ray_margin.begin(), whole.ray_margin.end()), 0.0);
  }
  // More shards than rays: some shards search nothing, the others a ray each.
  int total = 0;
  for (std::uint16_t k = 0; k < 8; ++k) total += passsearch::shard_rays(4, {k, 8}).count;
  EXPECT_EQ(total, 4);
  EXPECT_EQ(passsearch::shard_rays(4, {0, 8}).count, 0);
}

TEST(ShotRunShards, ZonesSplitOnceAndEachBestIsTheGridsBest) {
  for (int n : {1, 2, 3, 4, 5}) {
    std::multiset<int> seen;
    for (int k = 0; k < n; ++k)
      for (int z : passsearch::shard_zones({static_cast<std::uint16_t>(k), static_cast<std::uint16_t>(n)})) seen.insert(z);
    EXPECT_EQ(seen, (std::multiset<int>{0, 1, 2, 3})) << n << " shards";
  }
  const auto w = world();
  const auto pass = pass_input(*w);
  const gs::ZoneLayout layout;
  const auto all = gs::zones_for(pass.origin, pass.field, layout);
  auto backend = gs::make_cpu_backend(2);
  std::set<int> published;
  for (std::uint16_t k = 0; k < 2; ++k) {
    const passsearch::Shard sh{k, 2};
    const auto index = passsearch::shard_zones(sh);
    std::vector<model::RectT<double>> areas;
    for (int z : index) areas.push_back(all[static_cast<std::size_t>(z)]);
    gs::RunInput in;
    passsearch::make_run_input(pass, areas, in);
    in.step = passsearch::run_step_for(areas, 0.1);
    EXPECT_EQ(in.step, 0.1);  // the default layout fits at the paper's step
    const auto zones = backend->running_points(in);
    const auto m = passsearch::to_run_map(zones, index, areas, in.step, *w, sh, backend->name(), 2e-3);
    EXPECT_EQ(m->frame_id, 11u);
    EXPECT_EQ(m->shard, k);
    EXPECT_EQ(m->compute_time, 2e-3);
    EXPECT_EQ(m->ball.x, 2.5);
    ASSERT_EQ(view(m->zones).size(), 2u);
    for (const auto& z : view(m->zones)) {
      published.insert(z.index);
      EXPECT_EQ(z.index % 2, k);
      const auto& area = all[z.index];
      EXPECT_EQ(z.area.min.x, area.min.x);
      EXPECT_EQ(z.area.min.y, area.min.y);
      EXPECT_EQ(z.area.max.x, area.max.x);
      EXPECT_EQ(z.area.max.y, area.max.y);
      EXPECT_EQ(z.step, 0.1);
      const auto scores = view(z.scores);
      ASSERT_EQ(scores.size(), static_cast<std::size_t>(z.nx) * z.ny);
      EXPECT_LE(scores.size(), tiki_msg_MAX_RUN_CELLS);
      EXPECT_GT(scores.size(), 400u);
      const auto k_best = static_cast<int>(std::max_element(scores.begin(), scores.end()) - scores.begin());
      EXPECT_NEAR(z.best_score, scores[static_cast<std::size_t>(k_best)], 1e-6);
      // The best point is the best grid point (or one tying it in float).
      const model::Vec2 p{area.min.x + (k_best % z.nx) * z.step, area.min.y + (k_best / z.nx) * z.step};
      if ((vec(z.best) - p).norm() > 1e-9) {
        const auto kb = static_cast<std::size_t>(std::lround((z.best.y - area.min.y) / z.step) * z.nx +
                                                 std::lround((z.best.x - area.min.x) / z.step));
        EXPECT_EQ(scores[kb], scores[static_cast<std::size_t>(k_best)]) << "zone " << int(z.index);
      }
      EXPECT_TRUE(area.grown(1e-9).contains(vec(z.best)));
    }
  }
  EXPECT_EQ(published, (std::set<int>{0, 1, 2, 3}));
}

TEST(ShotRunShards, ALargeZoneCoarsensTheGridToFit) {
  const std::vector<model::RectT<double>> zones{{{0, 0}, {2, 2}}, {{-6, -4.5}, {6, 4.5}}};
  const double step = passsearch::run_step_for(zones, 0.1);
  EXPECT_GT(step, 0.1);
  const auto n = [&](double len) { return std::floor(len / step) + 1; };
  EXPECT_LE(n(12) * n(9), tiki_msg_MAX_RUN_CELLS);
  EXPECT_EQ(passsearch::run_step_for({zones[0]}, 0.1), 0.1);
}
