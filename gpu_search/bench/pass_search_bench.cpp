// gpu_search_bench: the serial reference and the CPU backend on the same random and scripted
// scenes; checks that they agree and prints median and p99 milliseconds and the speed-up, for the
// paper's grid (128 x 64, 32 robots, flat and chip) and a fine grid (512 x 256).
// Usage: gpu_search_bench [cpu runs per scene, default 100] [reference runs, default 1]
//                         [fine grid reference: 0/1, default 1]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../tests/scenes.hpp"

using namespace tiki::gpu_search;

namespace {

struct Stats {
  double median = 0, p99 = 0;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {};
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 99 / 100)]};
}

void run(const char* grid_name, Grid grid, int cpu_runs, int ref_runs, Backend& ref, Backend& cpu,
         std::size_t ref_scenes = 99) {
  std::vector<std::pair<const char*, PassSearchInput>> scenes = {
      {"random 1", test::random_scene(1, 16)}, {"random 2", test::random_scene(2, 16)},
      {"random 3", test::random_scene(3, 16)}, {"open mate", test::open_mate_scene()},
      {"nobody open", test::nobody_open_scene()}};
  std::vector<double> all_ref, all_cpu;
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const char* name = scenes[si].first;
    PassSearchInput& in = scenes[si].second;
    in.grid = grid;
    PassSearchResult r, c;
    std::vector<double> tr, tc;
    const int refs = si < ref_scenes ? ref_runs : 0;
    for (int i = 0; i < refs; ++i) {
      ref.search(in, r);
      tr.push_back(r.elapsed_ms);
    }
    for (int i = 0; i < cpu_runs; ++i) {
      cpu.search(in, c);
      tc.push_back(c.elapsed_ms);
    }
    const Stats sc = stats(tc);
    all_cpu.insert(all_cpu.end(), tc.begin(), tc.end());
    if (refs > 0) {
      const Stats sr = stats(tr);
      all_ref.insert(all_ref.end(), tr.begin(), tr.end());
      const test::Agreement a = test::compare(in, r, c);
      std::printf("%-6s %-12s ref %9.1f ms | cpu median %7.3f p99 %7.3f ms | x%6.1f | feasible ref %5zu cpu %5zu "
                  "| agree %s (unexplained: mate %d/%d, opp %d, feasible %d; explained %d of %d cells; "
                  "max dt %.4f s; scores > 0.06 apart %d of %d)\n",
                  grid_name, name, sr.median, sc.median, sc.p99, sr.median / sc.median, r.feasible.size(),
                  c.feasible.size(), a.ok() ? "yes" : "NO", a.mate_found_mismatch, a.mate_time_mismatch,
                  a.opp_time_mismatch, a.feasible_mismatch, a.explained, a.cells, a.max_time_diff, a.score_far,
                  a.feasible_common);
    } else {
      std::printf("%-6s %-12s cpu median %7.3f p99 %7.3f ms | feasible %zu\n", grid_name, name, sc.median,
                  sc.p99, c.feasible.size());
    }
  }
  const Stats sc = stats(all_cpu);
  if (!all_ref.empty()) {
    const Stats sr = stats(all_ref);
    std::printf("%-6s ALL          ref median %9.1f ms | cpu median %7.3f p99 %7.3f ms | speed-up x%.1f\n",
                grid_name, sr.median, sc.median, sc.p99, sr.median / sc.median);
  } else {
    std::printf("%-6s ALL          cpu median %7.3f p99 %7.3f ms\n", grid_name, sc.median, sc.p99);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int cpu_runs = argc > 1 ? std::atoi(argv[1]) : 100;
  const int ref_runs = argc > 2 ? std::atoi(argv[2]) : 1;
  const bool fine_ref = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  auto ref = make_reference_backend();
  auto cpu = make_backend(Preference::automatic);
  std::printf("backend: %s; grids: flat and chip together, 32 robots (16 + 16)\n", cpu->name().c_str());
  Grid paper;  // 128 x 64
  run("paper", paper, cpu_runs, ref_runs, *ref, *cpu);
  Grid fine;
  fine.directions = 512;
  fine.speeds = 256;
  run("fine", fine, std::max(1, cpu_runs / 10), fine_ref ? 1 : 0, *ref, *cpu, 1);  // reference: ~a minute
  return 0;
}
