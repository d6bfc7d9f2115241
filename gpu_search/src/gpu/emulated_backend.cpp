// The emulated GPU backend: every stage of dpps_steps.hpp as a host loop over its items.
#include "emulated_backend.hpp"

#include <chrono>
#include <vector>

#include "dpps_host.hpp"

namespace tiki::gpu_search::detail {
namespace {

class EmulatedBackend final : public Backend {
 public:
  std::string name() const override { return "gpu-emulated"; }

  void search(const PassSearchInput& in, PassSearchResult& out) override {
    const auto t0 = std::chrono::steady_clock::now();
    make_scene(in, hs_);
    const dpps::Scene& sc = hs_.scene;
    const int S = sc.speeds, D = sc.directions, P = sc.points, N = sc.n_robots;
    const int tables = D * P * N, pairs = sc.pairs(), cells = sc.cells();
    tb_.resize(static_cast<std::size_t>(2) * S * P);
    s_stop_.resize(static_cast<std::size_t>(2) * S);
    lines_.resize(D);
    g_.resize(tables);
    lb_.resize(tables);
    br_.resize(pairs);
    hit_.resize(pairs);
    work_.resize(pairs);
    cells_.resize(cells);
    cands_.resize(cells);
    dpps::Counters counters{0, 0, {-1, -1}};
    const dpps::Buffers b{tb_.data(), s_stop_.data(), lines_.data(), g_.data(), lb_.data(), br_.data(),
                          hit_.data(), work_.data(), cells_.data(), cands_.data(), &counters};

    for (int i = 0; i < 2 * S * P; ++i) dpps::ball_table_item(sc, b, i);
    for (int d = 0; d < D; ++d) dpps::line_item(sc, b, d);
    for (int i = 0; i < tables; ++i) dpps::robot_time_item(sc, b, i);
    for (int i = 0; i < tables; ++i) dpps::lower_bound_item(sc, b, i);
    for (int i = 0; i < pairs; ++i) dpps::bracket_item(sc, b, i);
    for (int i = 0; i < pairs; ++i)
      if (dpps::prune_item(sc, b, i)) work_[counters.n_work++] = i;
    for (int w = 0; w < counters.n_work; ++w) dpps::search_item(sc, b, work_[w]);
    for (int c = 0; c < cells; ++c) {
      dpps::CandOut cand;
      if (dpps::cell_item(sc, b, c, cand)) cands_[counters.n_cands++] = cand;
    }
    for (int i = 0; i < counters.n_cands; ++i) dpps::best_item(cands_.data(), i, counters.best);

    write_result(in, cands_.data(), counters.n_cands, counters.best, in.want_cells ? cells_.data() : nullptr, out);
    out.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  HostScene hs_;
  std::vector<float> tb_, g_, lb_;
  std::vector<double> s_stop_;
  std::vector<dpps::Line> lines_;
  std::vector<dpps::Bracket> br_;
  std::vector<dpps::Hit> hit_;
  std::vector<int> work_;
  std::vector<dpps::CellOut> cells_;
  std::vector<dpps::CandOut> cands_;
};

}  // namespace

std::unique_ptr<Backend> make_emulated_gpu_backend() { return std::make_unique<EmulatedBackend>(); }

}  // namespace tiki::gpu_search::detail
