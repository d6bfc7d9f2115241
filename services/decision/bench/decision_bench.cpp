// decision_bench: how long tiki-decision's play takes per world state, 11 robots a side, with
// every map fresh (pass/map with its 256 best passes, shot/map's 32 rays, run/map's four zones)
// and with none (the decider's own shot search instead); p50 and p99 against the 2 ms budget.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "scene.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/decision/paper_play.hpp"

namespace {

using namespace tiki;
using namespace tiki::decision;
using model::Vec2;

constexpr double kBudgetMs = 2.0;
constexpr int kFrames = 3000;

struct Result {
  double p50, p99, max;
};

Result run(bool with_maps, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-5.5, 5.5), uy(-4.0, 4.0), uv(-1.5, 1.5);
  testing::Scene sc({0, 0});
  Decider d = paper_decider(Settings{}, Tactics{}, Physics{});
  sc.command(tiki_msg_CMD_FORCE_START);
  std::vector<double> ms;
  for (int frame = 0; frame < kFrames; ++frame) {
    clear(sc.world->ours);
    clear(sc.world->theirs);
    testing::Scene::add(sc.world->ours, 0, {-5.8, 0});
    testing::Scene::add(sc.world->theirs, 0, {5.8, 0});
    for (int i = 1; i < 11; ++i) {
      testing::Scene::add(sc.world->ours, i, {ux(rng), uy(rng)});
      testing::Scene::add(sc.world->theirs, i, {ux(rng), uy(rng)});
      sc.world->ours._buffer[i].vel = {uv(rng), uv(rng)};
      sc.world->theirs._buffer[i].vel = {uv(rng), uv(rng)};
    }
    const Vec2 ball{ux(rng), uy(rng)};
    sc.set_ball(ball);
    if (frame % 3 == 0) sc.world->ball.vel = {uv(rng) * 2, uv(rng) * 2};
    else sc.world->ball.vel = {0, 0};
    const std::uint64_t id = sc.world->frame_id + 1;

    PassMapMerger::Merged pm;
    pm.frame_id = id;
    pm.shards = pm.shard_count = 1;
    for (int k = 0; k < 256; ++k) {
      tiki_msg_PassCandidate p{};
      p.kind = k % 3 == 0 ? tiki_msg_KICK_CHIP : tiki_msg_KICK_FLAT;
      p.receiver_id = static_cast<std::uint8_t>(1 + k % 10);
      const Vec2 at = vec(sc.world->ours._buffer[p.receiver_id].pos);
      p.receive_point = msg(at);
      p.direction = (at - ball).angle();
      p.kick_speed = 4;
      p.receive_time = 1;
      p.margin = 0.5;
      p.opponent_time = 1.5;
      p.score = 1.0 - 0.01 * k;
      pm.feasible.push_back(p);
    }
    pm.best_flat = pm.feasible[1];
    pm.best_chip = pm.feasible[0];
    ShotRays sr;
    sr.frame_id = id;
    sr.origin = ball;
    sr.kick_speed = 6;
    sr.shards = sr.shard_count = 1;
    for (int k = 0; k < 32; ++k) sr.margin.push_back(k > 10 && k < 20 && frame % 2 ? 0.3 : -0.2);
    RunGrid rg;
    rg.frame_id = id;
    rg.ball = ball;
    rg.shards = rg.shard_count = 1;
    for (int z = 0; z < kZones; ++z) {
      ZoneGrid g;
      g.index = z;
      g.step = 0.1;
      g.nx = 30;
      g.ny = 20;
      g.area.min = {std::min(ball.x + 0.5 + 1.5 * (z / 2), 3.0), z % 2 ? 0.5 : -2.5};
      g.area.max = g.area.min + Vec2{2.9, 1.9};
      g.scores.assign(600, 0.5f);
      g.best = g.area.min + Vec2{1.0, 1.0};
      g.best_score = 0.9;
      rg.zones[z] = g;
    }
    const Maps maps = with_maps ? Maps{&pm, &sr, &rg} : Maps{};
    ++sc.world->frame_id;
    const auto t0 = std::chrono::steady_clock::now();
    const auto v = d.decide(*sc.world, &sc.ref, maps, 100.0 + frame / 60.0);
    const auto t1 = std::chrono::steady_clock::now();
    if (v.size() != 11) std::fprintf(stderr, "frame %d: %zu intents\n", frame, v.size());
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[ms.size() * 99 / 100], ms.back()};
}

}  // namespace

int main() {
  bool ok = true;
  for (bool maps : {true, false}) {
    const Result r = run(maps, 7);
    const bool in = r.p99 <= kBudgetMs;
    ok = ok && in;
    std::printf("decision_bench %-26s 11 v 11, %d states: p50 %.3f ms  p99 %.3f ms  max %.3f ms  (budget %.1f ms: %s)\n",
                maps ? "every map fresh:" : "no maps (own shot search):", kFrames, r.p50, r.p99, r.max, kBudgetMs,
                in ? "within" : "OVER");
  }
  return ok ? 0 : 1;
}
