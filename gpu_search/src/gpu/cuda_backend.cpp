// The CUDA backend: the input as a plain scene, the stages on the GPU (cuda_backend.cu), the
// candidates back into the result, sorted as the API promises; the shot search's rays and the
// running points' grid points on the GPU too.
#include "cuda_backend.hpp"

#include <chrono>

#include "cuda_dpps.hpp"
#include "dpps_host.hpp"
#include "shot_run_host.hpp"

namespace tiki::gpu_search {
namespace {

class CudaBackend final : public Backend {
 public:
  explicit CudaBackend(std::unique_ptr<detail::CudaDpps> gpu) : gpu_(std::move(gpu)) {}
  std::string name() const override { return "cuda " + gpu_->device_name(); }

  void search(const PassSearchInput& in, PassSearchResult& out) override {
    const auto t0 = std::chrono::steady_clock::now();
    detail::make_scene(in, hs_);
    const detail::DppsDownload got = gpu_->run(hs_.scene, in.want_cells);
    detail::write_result(in, got.cands, got.n_cands, got.best, got.cells, out);
    out.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  // The items on the GPU, the rest as on the host.
  ShotResult shot_search(const ShotInput& in) override {
    detail::make_shot_scene(in, shot_);
    return detail::finish_shot(in, shot_.scene, gpu_->shot_margins(shot_.scene));
  }
  std::vector<RunZone> running_points(const RunInput& in) override {
    detail::make_run_scene(in, run_);
    return detail::finish_run(run_.scene, gpu_->run_scores(run_.scene));
  }

 private:
  std::unique_ptr<detail::CudaDpps> gpu_;
  detail::HostScene hs_;
  detail::HostShot shot_;
  detail::HostRun run_;
};

}  // namespace

std::unique_ptr<Backend> make_cuda_backend(std::string& why_not) {
  auto gpu = detail::CudaDpps::create(why_not);
  if (!gpu) return nullptr;
  return std::make_unique<CudaBackend>(std::move(gpu));
}

}  // namespace tiki::gpu_search
