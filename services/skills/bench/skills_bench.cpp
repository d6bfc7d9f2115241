// skills_bench: how long tiki-skills' motion (path planning among the robots, then the crash
// limit) takes with 11 robots of ours planning among 22, in random scenes: p50 and p99 per robot
// and per frame (all 11) against the 1 ms per robot budget, and how often the straight way of
// before (path.hpp only) would hit a robot within the planning horizon against the planned way.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "percentile.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/skills/motion.hpp"

namespace {

using namespace tiki;
using model::Vec2;
using skills::bench::pct;

constexpr double kBudgetMs = 1.0;  // per robot (issue 15)
constexpr int kScenes = 1000;
constexpr int kFramesPerScene = 3;  // the first without ours' plans, the next with them
constexpr int kPerTeam = 11;

}  // namespace

int main() {
  skills::Settings s;
  const model::Field field = model::Field::division_a();
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> ux(-5.5, 5.5), uy(-4.2, 4.2), uv(-1.5, 1.5), u01(0, 1);
  std::vector<double> per_robot, per_frame;
  int planned = 0, direct_hits = 0, planned_hits = 0, candidates = 0;
  for (int scene = 0; scene < kScenes; ++scene) {
    skills::Motion motion(s);
    dds::Sample<tiki_msg_WorldState> w{&tiki_msg_WorldState_desc};
    for (const bool ours : {true, false}) {
      for (int i = 0; i < kPerTeam; ++i) {
        tiki_msg_RobotState r{};
        r.id = static_cast<std::uint8_t>(i);
        r.pos = {ux(rng), uy(rng)};
        r.vel = {uv(rng), uv(rng)};
        r.visible = true;
        push(ours ? w->ours : w->theirs, r);
      }
    }
    const Vec2 ball{ux(rng), uy(rng)};
    std::vector<skills::Drive> drives(kPerTeam);
    for (auto& d : drives) {
      d.target = {ux(rng), uy(rng)};
      d.keep_off = u01(rng) < 0.3 ? model::rules::kStopBallDistance + s.robot.radius : 0.0;
    }
    double now = 100.0;
    for (int frame = 0; frame < kFramesPerScene; ++frame, now += 1.0 / 60) {
      w->t_capture = now;
      const auto t0 = std::chrono::steady_clock::now();
      motion.see(*w, now);
      double frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      for (int i = 0; i < kPerTeam; ++i) {
        const auto a = std::chrono::steady_clock::now();
        const auto c = motion.drive(w->ours._buffer[i], drives[i], ball, field, now, 1.0 / 60);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
        (void)c;
        per_robot.push_back(ms);
        frame_ms += ms;
        const auto& p = motion.plan(static_cast<std::uint8_t>(i));
        ++planned;
        candidates += p.candidates;
        if (p.candidates > 2) ++direct_hits;  // the direct way hit: intermediate points were tried
        if (!p.clear) ++planned_hits;
      }
      per_frame.push_back(frame_ms);
    }
  }
  const double r50 = pct(per_robot, 0.5), r99 = pct(per_robot, 0.99), rmax = pct(per_robot, 1.0);
  std::printf("skills_bench: %d scenes x %d frames, %d of ours planning among %d robots\n", kScenes,
              kFramesPerScene, kPerTeam, 2 * kPerTeam);
  std::printf("per robot: p50 %.3f ms, p99 %.3f ms, max %.3f ms (budget %.1f ms: %s)\n", r50, r99, rmax,
              kBudgetMs, r99 <= kBudgetMs ? "within" : "OVER");
  std::printf("per frame (%d robots): p50 %.3f ms, p99 %.3f ms\n", kPerTeam, pct(per_frame, 0.5),
              pct(per_frame, 0.99));
  std::printf("candidates rolled out per robot: %.1f on average\n", static_cast<double>(candidates) / planned);
  std::printf("within %.1f s: the straight way hits a robot for %.1f%% of robots, the planned way for %.1f%%\n",
              s.plan_horizon, 100.0 * direct_hits / planned, 100.0 * planned_hits / planned);
  return 0;
}
