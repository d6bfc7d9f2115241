// The host side shared by the GPU-style backends (CUDA and emulated): the input as a plain
// dpps::Scene, and the stages' output back into a PassSearchResult.
#pragma once

#include <vector>

#include "dpps_steps.hpp"
#include "tiki/gpu_search/pass_search.hpp"

namespace tiki::gpu_search::detail {

// The scene's arrays live here; scene points into them.
struct HostScene {
  std::vector<dpps::Robot> robots;
  std::vector<Vec2> opps;
  dpps::Scene scene{};
};
void make_scene(const PassSearchInput& in, HostScene& hs);

// out.feasible (sorted by kind, direction, speed) from the n candidates, the bests from the
// slots best[kind], and out.cells from cells (cleared when cells is null).
void write_result(const PassSearchInput& in, const dpps::CandOut* cands, int n, const int* best,
                  const dpps::CellOut* cells, PassSearchResult& out);

}  // namespace tiki::gpu_search::detail
