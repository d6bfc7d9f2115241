// The real tiki-passsearch, two shards, with the test playing the world model: every world state is
// answered on pass/map, shot/map and run/map by both shards, each map naming the state's frame,
// its shard and its compute time; together the two shards' ray blocks cover the whole goal mouth
// once and their zones are the four zones of the layout, each zone's best point its grid's best.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/gpu_search/zones.hpp"

using namespace tiki;
using test::Proc;

namespace {

// The ball just past midfield, a passer behind it, their keeper and two defenders.
dds::Sample<tiki_msg_WorldState> state(std::uint64_t frame) {
  dds::Sample<tiki_msg_WorldState> w(&tiki_msg_WorldState_desc);
  w->frame_id = frame;
  w->t_capture = now_s();
  w->t_state = w->t_capture;
  w->ball.pos = {0.5, -0.5};
  w->ball.confidence = 1;
  const auto robot = [&](bool ours, int id, double x, double y) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {x, y};
    push(ours ? w->ours : w->theirs, r);
  };
  robot(true, 0, 0.35, -0.5);
  robot(true, 3, 2.5, 1.5);
  robot(false, 0, 5.8, 0.0);
  robot(false, 1, 3.0, -1.0);
  robot(false, 2, 2.0, 2.5);
  return w;
}

struct Shot {
  std::uint16_t shard_count, rays, ray_first;
  double compute_time;
  std::string backend;
  tiki_msg_Vec2 origin;
  std::vector<double> margins;
};
struct Zone {
  int index;
  tiki_msg_Rect area;
  int nx, ny;
  double step;
  tiki_msg_Vec2 best;
  double best_score;
  std::vector<float> scores;
};
struct RunAnswer {
  std::uint16_t shard_count;
  double compute_time;
  std::vector<Zone> zones;
};
using Key = std::pair<std::uint64_t, std::uint16_t>;  // frame, shard

class Rig {
 public:
  Rig() : world_(participant_, topics::world_state), pass_(participant_, topics::pass_map),
          shot_(participant_, topics::shot_map), run_(participant_, topics::run_map), loop_(participant_) {
    loop_.on_data(pass_, [this](std::vector<dds::Sample<tiki_msg_PassMap>>& samples) {
      for (auto& s : samples)
        if (s.valid()) pass[{s->frame_id, s->shard}] = s->compute_time;
    });
    loop_.on_data(shot_, [this](std::vector<dds::Sample<tiki_msg_ShotMap>>& samples) {
      for (auto& s : samples) {
        if (!s.valid()) continue;
        Shot m{s->shard_count, s->rays, s->ray_first, s->compute_time, str(s->backend), s->origin, {}};
        for (double d : view(s->ray_margin)) m.margins.push_back(d);
        shot[{s->frame_id, s->shard}] = std::move(m);
      }
    });
    loop_.on_data(run_, [this](std::vector<dds::Sample<tiki_msg_RunMap>>& samples) {
      for (auto& s : samples) {
        if (!s.valid()) continue;
        RunAnswer m{s->shard_count, s->compute_time, {}};
        for (const auto& z : view(s->zones)) {
          const auto sc = view(z.scores);
          m.zones.push_back({z.index, z.area, z.nx, z.ny, z.step, z.best, z.best_score, {sc.begin(), sc.end()}});
        }
        run[{s->frame_id, s->shard}] = std::move(m);
      }
    });
  }

  // Writes a state every 50 ms until both shards have answered one on all three topics: its frame, or 0.
  std::uint64_t answered_by_both(double timeout_s) {
    std::uint64_t frame = 0, both = 0;
    const auto done = [&] {
      for (const auto& [key, m] : run) {
        const bool all = [&] {
          for (std::uint16_t k = 0; k < 2; ++k)
            if (!pass.count({key.first, k}) || !shot.count({key.first, k}) || !run.count({key.first, k})) return false;
          return true;
        }();
        if (all) both = key.first;
      }
      return both != 0;
    };
    const double end = steady_s() + timeout_s;
    while (steady_s() < end) {
      world_.write(*state(++frame));
      if (loop_.run_until(done, 0.05)) return both;
    }
    return 0;
  }

  std::map<Key, double> pass;  // compute time
  std::map<Key, Shot> shot;
  std::map<Key, RunAnswer> run;

 private:
  dds::Participant participant_{0};
  dds::Writer<tiki_msg_WorldState> world_;
  dds::Reader<tiki_msg_PassMap> pass_;
  dds::Reader<tiki_msg_ShotMap> shot_;
  dds::Reader<tiki_msg_RunMap> run_;
  Loop loop_;
};

Proc shard(int k) {
  return Proc({TIKI_PASSSEARCH_BIN, "--shard=" + std::to_string(k) + "/2", "--instance=shard" + std::to_string(k),
               "--backend=cpu", "--threads=1"});
}

}  // namespace

TEST(PassSearchEndToEnd, TwoShardsAnswerPassShotAndRunMapsCoveringEverything) {
  Rig rig;
  Proc s0 = shard(0), s1 = shard(1);
  const std::uint64_t frame = rig.answered_by_both(20);
  ASSERT_NE(frame, 0u) << "the two shards never answered one state on all three topics";

  // shot/map: each shard a contiguous block; together every ray of the mouth once.
  std::vector<double> margins;
  for (std::uint16_t k = 0; k < 2; ++k) {
    const Shot& s = rig.shot.at({frame, k});
    EXPECT_EQ(s.shard_count, 2);
    EXPECT_EQ(s.rays, 32);
    EXPECT_EQ(s.ray_first, margins.size()) << "shard " << k;
    EXPECT_EQ(s.backend.rfind("cpu", 0), 0u) << s.backend;
    EXPECT_EQ(s.origin.x, 0.5);
    EXPECT_EQ(s.origin.y, -0.5);
    EXPECT_GT(s.compute_time, 0.0);
    EXPECT_LT(s.compute_time, 1.0);
    margins.insert(margins.end(), s.margins.begin(), s.margins.end());
  }
  EXPECT_EQ(margins.size(), 32u);

  // run/map: shard k the zones with index % 2 == k, at the layout's areas around the ball.
  const auto areas = gpu_search::zones_for({0.5, -0.5}, model::Field{}, gpu_search::ZoneLayout{});
  std::set<int> zones;
  for (std::uint16_t k = 0; k < 2; ++k) {
    const RunAnswer& r = rig.run.at({frame, k});
    EXPECT_EQ(r.shard_count, 2);
    EXPECT_GT(r.compute_time, 0.0);
    EXPECT_LT(r.compute_time, 1.0);
    ASSERT_EQ(r.zones.size(), 2u);
    for (const Zone& z : r.zones) {
      EXPECT_EQ(z.index % 2, k);
      zones.insert(z.index);
      const auto& a = areas[static_cast<std::size_t>(z.index)];
      EXPECT_NEAR(z.area.min.x, a.min.x, 1e-12);
      EXPECT_NEAR(z.area.max.y, a.max.y, 1e-12);
      EXPECT_EQ(z.step, 0.1);
      ASSERT_EQ(z.scores.size(), static_cast<std::size_t>(z.nx * z.ny));
      EXPECT_NEAR(z.best_score, *std::max_element(z.scores.begin(), z.scores.end()), 1e-6);
    }
  }
  EXPECT_EQ(zones, (std::set<int>{0, 1, 2, 3}));

  std::printf("compute times (ms) pass / shot / run: shard 0 %.2f / %.2f / %.2f, shard 1 %.2f / %.2f / %.2f\n",
              rig.pass.at({frame, 0}) * 1e3, rig.shot.at({frame, 0}).compute_time * 1e3,
              rig.run.at({frame, 0}).compute_time * 1e3, rig.pass.at({frame, 1}) * 1e3,
              rig.shot.at({frame, 1}).compute_time * 1e3, rig.run.at({frame, 1}).compute_time * 1e3);
}
