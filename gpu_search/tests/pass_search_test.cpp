// The CPU backend against the serial reference on random scenes, and hand-built scenes with the
// answers a person expects.
#include <gtest/gtest.h>

#include "scenes.hpp"

namespace tiki::gpu_search {
namespace {

// A grid small enough for the reference to run in a fraction of a second per scene.
Grid test_grid() {
  Grid g;
  g.directions = 48;
  g.speeds = 16;
  return g;
}

TEST(PassSearch, CpuBackendAgreesWithReferenceOnRandomScenes) {
  auto ref = make_reference_backend();
  auto cpu = make_cpu_backend(2);
  int feasible = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    PassSearchInput in = test::random_scene(seed, seed % 2 ? 6 : 11);
    in.grid = test_grid();
    PassSearchResult r, c;
    ref->search(in, r);
    cpu->search(in, c);
    const test::Agreement a = test::compare(in, r, c);
    EXPECT_TRUE(a.ok()) << "seed " << seed << ": mate found " << a.mate_found_mismatch << ", mate t "
                        << a.mate_time_mismatch << ", opp t " << a.opp_time_mismatch << ", feasible "
                        << a.feasible_mismatch << ", scores far " << a.score_far << "/" << a.feasible_common;
    EXPECT_LE(a.explained, a.cells / 20) << "seed " << seed;
    feasible += static_cast<int>(c.feasible.size());
    // The bests are the top scores of the feasible list, and of their kind.
    if (c.best_flat) {
      EXPECT_EQ(c.best_flat->kind, Kind::flat);
      for (const Candidate& x : c.feasible) {
        if (x.kind == Kind::flat) {
          EXPECT_LE(x.score, c.best_flat->score);
        }
      }
    }
  }
  EXPECT_GT(feasible, 0);  // the scenes do exercise feasible passes
}

TEST(PassSearch, RepeatedSearchesGiveTheSameAnswer) {
  auto cpu = make_cpu_backend(2);
  PassSearchInput in = test::random_scene(42, 16);
  PassSearchResult a, b;
  cpu->search(in, a);
  cpu->search(in, b);
  ASSERT_EQ(a.feasible.size(), b.feasible.size());
  for (std::size_t i = 0; i < a.feasible.size(); ++i) EXPECT_EQ(a.feasible[i].score, b.feasible[i].score);
}

TEST(PassSearch, OpenTeammateGetsAFlatPass) {
  auto cpu = make_backend(Preference::cpu);
  const PassSearchInput in = test::open_mate_scene();
  PassSearchResult out;
  cpu->search(in, out);
  ASSERT_TRUE(out.best_flat.has_value());
  EXPECT_EQ(out.best_flat->mate_id, 2);
  // A firm pass straight at the teammate is among the feasible ones.
  const double to_mate = (in.ours[2].pos - in.origin).angle();
  const int d = static_cast<int>(std::lround(to_mate / in.grid.dir_span * in.grid.directions));
  EXPECT_TRUE(out.cells[out.cell_index(Kind::flat, d, in.grid.speeds / 2, in.grid)].feasible);
  EXPECT_GT(out.best_flat->features.margin, in.margin_threshold);
}

TEST(PassSearch, BlockedLaneLeavesOnlyChips) {
  auto cpu = make_cpu_backend(2);
  const PassSearchInput in = test::blocked_lane_scene();
  PassSearchResult out;
  cpu->search(in, out);
  EXPECT_FALSE(out.best_flat.has_value());
  ASSERT_TRUE(out.best_chip.has_value());
  EXPECT_EQ(out.best_chip->mate_id, 2);
  for (const Candidate& c : out.feasible) EXPECT_EQ(c.kind, Kind::chip);
  // And the reference says the same.
  PassSearchResult ref;
  make_reference_backend()->search(in, ref);
  EXPECT_FALSE(ref.best_flat.has_value());
  EXPECT_TRUE(ref.best_chip.has_value());
}

TEST(PassSearch, NobodyOpenMeansNoFeasiblePass) {
  auto cpu = make_cpu_backend(2);
  const PassSearchInput in = test::nobody_open_scene();
  PassSearchResult out;
  cpu->search(in, out);
  EXPECT_TRUE(out.feasible.empty()) << out.feasible.size() << " feasible, e.g. kind "
                                    << (out.feasible.empty() ? -1 : static_cast<int>(out.feasible[0].kind));
  EXPECT_FALSE(out.best_flat.has_value());
  EXPECT_FALSE(out.best_chip.has_value());
}

TEST(PassSearch, OpenAngleIsTheLargestUnshadowedGap) {
  const model::Field f;
  const Vec2 p{4.0, 0.0};
  const double full = (f.post(true, true) - p).angle() - (f.post(true, false) - p).angle();
  EXPECT_NEAR(open_goal_angle(f, p, {}, 0.11), full, 1e-12);
  // A robot on the axis halves the mouth, minus its shadow.
  const std::vector<RobotState> one{{0, {5.0, 0.0}, {}, false}};
  const double half_shadow = std::asin(0.11 / 1.0);
  EXPECT_NEAR(open_goal_angle(f, p, one, 0.11), full / 2 - half_shadow, 1e-12);
}

}  // namespace
}  // namespace tiki::gpu_search
