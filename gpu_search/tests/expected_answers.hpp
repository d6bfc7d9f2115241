// What every pass-search backend must answer on the hand-built scenes (the expectations its test
// runs on it), the small grid the tests search, and the CUDA backend where one can run.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "scenes.hpp"
#if defined(TIKI_GPU_SEARCH_CUDA)
#include "../src/gpu/cuda_backend.hpp"
#endif

namespace tiki::gpu_search::test {

// Small enough for the reference and the emulation to run in a fraction of a second per scene.
inline Grid test_grid() {
  Grid g;
  g.directions = 48;
  g.speeds = 16;
  return g;
}

// An open teammate gets a flat pass, and a firm pass straight at it is among the feasible ones.
inline void expect_open_mate_gets_flat_pass(Backend& b) {
  const PassSearchInput in = open_mate_scene();
  PassSearchResult out;
  b.search(in, out);
  ASSERT_TRUE(out.best_flat.has_value()) << b.name();
  EXPECT_EQ(out.best_flat->mate_id, 2);
  const double to_mate = (in.ours[2].pos - in.origin).angle();
  const int d = static_cast<int>(std::lround(to_mate / in.grid.dir_span * in.grid.directions));
  EXPECT_TRUE(out.cells[out.cell_index(Kind::flat, d, in.grid.speeds / 2, in.grid)].feasible);
  EXPECT_GT(out.best_flat->features.margin, in.margin_threshold);
}

// A lane blocked halfway by an opponent leaves only chips.
inline void expect_blocked_lane_leaves_only_chips(Backend& b) {
  const PassSearchInput in = blocked_lane_scene();
  PassSearchResult out;
  b.search(in, out);
  EXPECT_FALSE(out.best_flat.has_value()) << b.name();
  ASSERT_TRUE(out.best_chip.has_value()) << b.name();
  EXPECT_EQ(out.best_chip->mate_id, 2);
  for (const Candidate& c : out.feasible) EXPECT_EQ(c.kind, Kind::chip);
}

// Nobody open: no feasible pass at all.
inline void expect_nobody_open_means_no_pass(Backend& b) {
  PassSearchResult out;
  b.search(nobody_open_scene(), out);
  EXPECT_TRUE(out.feasible.empty()) << b.name() << ": " << out.feasible.size() << " feasible, e.g. kind "
                                    << (out.feasible.empty() ? -1 : static_cast<int>(out.feasible[0].kind));
  EXPECT_FALSE(out.best_flat.has_value());
  EXPECT_FALSE(out.best_chip.has_value());
}

// The same feasible passes (by kind, direction, speed) with the same scores, and the same bests.
inline void expect_same_candidates(const PassSearchResult& a, const PassSearchResult& b) {
  ASSERT_EQ(a.feasible.size(), b.feasible.size());
  for (std::size_t i = 0; i < a.feasible.size(); ++i) {
    EXPECT_EQ(a.feasible[i].kind, b.feasible[i].kind);
    EXPECT_EQ(a.feasible[i].dir, b.feasible[i].dir);
    EXPECT_EQ(a.feasible[i].speed, b.feasible[i].speed);
    EXPECT_EQ(a.feasible[i].score, b.feasible[i].score);
  }
  ASSERT_EQ(a.best_flat.has_value(), b.best_flat.has_value());
  ASSERT_EQ(a.best_chip.has_value(), b.best_chip.has_value());
  if (a.best_flat) {
    EXPECT_EQ(a.best_flat->score, b.best_flat->score);
  }
  if (a.best_chip) {
    EXPECT_EQ(a.best_chip->score, b.best_chip->score);
  }
}

// Without cells a backend finds the same passes and bests.
inline void expect_same_passes_without_cells(Backend& b, PassSearchInput in) {
  PassSearchResult with, without;
  b.search(in, with);
  in.want_cells = false;
  b.search(in, without);
  EXPECT_EQ(with.cells.size(), static_cast<std::size_t>(kKinds) * in.grid.directions * in.grid.speeds);
  EXPECT_TRUE(without.cells.empty());
  EXPECT_FALSE(with.feasible.empty());
  expect_same_candidates(with, without);
}

// The CUDA backend, or nullptr and why not (built without CUDA, or no GPU present); either way it
// says so on stdout, so that a log shows whether the CUDA tests ran.
inline std::unique_ptr<Backend> cuda_backend(std::string& why_not) {
#if defined(TIKI_GPU_SEARCH_CUDA)
  std::unique_ptr<Backend> b = make_cuda_backend(why_not);
#else
  std::unique_ptr<Backend> b;
  why_not = "not built with CUDA (no nvcc found)";
#endif
  if (b) {
    std::printf("CUDA backend: %s\n", b->name().c_str());
  } else {
    std::printf("CUDA backend not run: %s\n", why_not.c_str());
  }
  return b;
}

}  // namespace tiki::gpu_search::test
