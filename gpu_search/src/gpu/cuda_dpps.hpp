// The stages of dpps_steps.hpp and the items of shot_run_steps.hpp on the GPU, behind an interface
// free of CUDA types (C++17), so that the Backend around it (cuda_backend.cpp) is ordinary C++.
#pragma once

#include <memory>
#include <string>

#include "dpps_steps.hpp"
#include "shot_run_steps.hpp"

namespace tiki::gpu_search::detail {

// What comes back from the GPU; the pointers stay valid until the next run.
struct DppsDownload {
  const dpps::CandOut* cands = nullptr;  // feasible cells, in no particular order
  int n_cands = 0;
  int best[2] = {-1, -1};                // slots in cands of the best flat and chip
  const dpps::CellOut* cells = nullptr;  // every verdict (only when asked for)
};

class CudaDpps {
 public:
  // nullptr with why_not set when no GPU can be used.
  static std::unique_ptr<CudaDpps> create(std::string& why_not);
  ~CudaDpps();
  CudaDpps(const CudaDpps&) = delete;
  CudaDpps& operator=(const CudaDpps&) = delete;

  std::string device_name() const;
  // Uploads the scene (its pointers in host memory), runs every stage on the GPU and downloads
  // the candidates, the bests and, when want_cells, the cells. Throws std::runtime_error naming
  // the failed CUDA call.
  DppsDownload run(const dpps::Scene& scene, bool want_cells);
  // shot_ray_item for every searched ray: scene.count margins. run_item for every grid point: scene.points
  // scores, zone after zone. The scenes' pointers in host memory; what comes back stays valid
  // until the next call; errors as run's.
  const double* shot_margins(const shot_run::ShotScene& scene);
  const double* run_scores(const shot_run::RunScene& scene);

 private:
  struct Impl;
  explicit CudaDpps(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiki::gpu_search::detail
