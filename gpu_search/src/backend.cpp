// Picking the backend at run time, with one log line saying which and why; the host defaults of
// the shot search and the running points.
#include <spdlog/spdlog.h>

#include "gpu/cuda_backend.hpp"
#include "tiki/gpu_search/pass_search.hpp"
#include "tiki/gpu_search/running_points.hpp"
#include "tiki/gpu_search/shot_search.hpp"

namespace tiki::gpu_search {

// The host's loops over the items (qualified: the members hide the free functions).
ShotResult Backend::shot_search(const ShotInput& in) { return gpu_search::shot_search(in); }
std::vector<RunZone> Backend::running_points(const RunInput& in) { return gpu_search::running_points(in); }

std::unique_ptr<Backend> make_backend(Preference pref, int threads) {
  std::string why;
  if (pref == Preference::cpu) {
    why = "CPU asked for";
  } else {
#if defined(TIKI_GPU_SEARCH_CUDA)
    if (auto cuda = make_cuda_backend(why)) {
      spdlog::info("gpu_search: backend {} ({})", cuda->name(), "CUDA on the GPU present");
      return cuda;
    }
#else
    why = "no CUDA backend in this build";
#endif
  }
  auto cpu = make_cpu_backend(threads);
  spdlog::info("gpu_search: backend {} ({})", cpu->name(), why);
  return cpu;
}

}  // namespace tiki::gpu_search
