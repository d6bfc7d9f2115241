// The stages of dpps_steps.hpp as CUDA kernels: one kernel per stage, a grid-stride loop calling
// the stage's item function. Device buffers grow only when a larger grid or robot count comes;
// one stream; the scene goes up and the results come down through pinned host buffers: the
// counters (with the bests) first, then that many candidates and, only when asked for, the cells.
// The shot search's rays and the running points' grid points (shot_run_steps.hpp) the same way:
// one kernel each, only the margins or the scores come back.
#include <cuda_runtime.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "cuda_dpps.hpp"

namespace tiki::gpu_search::detail {
namespace {

constexpr int kThreads = 256;       // per block (a power of two: the best stage reduces by halves)
constexpr int kSearchThreads = 128;  // SBIP's stack is large: fewer threads per block

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess)
    throw std::runtime_error(std::string("gpu_search cuda: ") + what + ": " + cudaGetErrorName(e) + " (" +
                             cudaGetErrorString(e) + ")");
}

// Device memory that only grows (its contents are not kept).
template <class T>
class DeviceArray {
 public:
  DeviceArray() = default;
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  ~DeviceArray() {
    if (p_) cudaFree(p_);
  }
  T* reserve(std::size_t n, const char* what) {
    if (n > cap_) {
      if (p_) cudaFree(p_);
      p_ = nullptr;
      cap_ = 0;
      check(cudaMalloc(&p_, n * sizeof(T)), what);
      cap_ = n;
    }
    return p_;
  }

 private:
  T* p_ = nullptr;
  std::size_t cap_ = 0;
};

// Page-locked host memory (fast, asynchronous copies), only growing too.
template <class T>
class PinnedArray {
 public:
  PinnedArray() = default;
  PinnedArray(const PinnedArray&) = delete;
  PinnedArray& operator=(const PinnedArray&) = delete;
  ~PinnedArray() {
    if (p_) cudaFreeHost(p_);
  }
  T* reserve(std::size_t n, const char* what) {
    if (n > cap_) {
      if (p_) cudaFreeHost(p_);
      p_ = nullptr;
      cap_ = 0;
      check(cudaMallocHost(&p_, n * sizeof(T)), what);
      cap_ = n;
    }
    return p_;
  }
  T* get() const { return p_; }

 private:
  T* p_ = nullptr;
  std::size_t cap_ = 0;
};

// ---- kernels ----

template <class Item>
__global__ void map_kernel(dpps::Scene sc, dpps::Buffers b, int n) {
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) Item{}(sc, b, i);
}

struct BallTable {
  __device__ void operator()(const dpps::Scene& sc, const dpps::Buffers& b, int i) const {
    dpps::ball_table_item(sc, b, i);
  }
};
struct Lines {
  __device__ void operator()(const dpps::Scene& sc, const dpps::Buffers& b, int i) const {
    dpps::line_item(sc, b, i);
  }
};
struct RobotTimes {
  __device__ void operator()(const dpps::Scene& sc, const dpps::Buffers& b, int i) const {
    dpps::robot_time_item(sc, b, i);
  }
};
struct LowerBounds {
  __device__ void operator()(const dpps::Scene& sc, const dpps::Buffers& b, int i) const {
    dpps::lower_bound_item(sc, b, i);
  }
};
struct Brackets {
  __device__ void operator()(const dpps::Scene& sc, const dpps::Buffers& b, int i) const {
    dpps::bracket_item(sc, b, i);
  }
};
struct Prune {  // the pairs still to search go into a list, so that the search's threads all work
  __device__ void operator()(const dpps::Scene& sc, const dpps::Buffers& b, int i) const {
    if (dpps::prune_item(sc, b, i)) b.work[atomicAdd(&b.counters->n_work, 1)] = i;
  }
};
struct Cells {
  __device__ void operator()(const dpps::Scene& sc, const dpps::Buffers& b, int i) const {
    dpps::CandOut cand;
    if (dpps::cell_item(sc, b, i, cand)) b.cands[atomicAdd(&b.counters->n_cands, 1)] = cand;
  }
};

// Over the list the prune stage made; its length is known on the device only.
__global__ void search_kernel(dpps::Scene sc, dpps::Buffers b) {
  const int n = b.counters->n_work;
  for (int w = blockIdx.x * blockDim.x + threadIdx.x; w < n; w += gridDim.x * blockDim.x)
    dpps::search_item(sc, b, b.work[w]);
}

// A value per item: shot_run_steps.hpp's items.
template <class Scene, class Item>
__global__ void value_kernel(Scene sc, double* out, int n) {
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) out[i] = Item{}(sc, i);
}

struct ShotRay {
  __device__ double operator()(const shot_run::ShotScene& sc, int i) const { return shot_run::shot_ray_item(sc, i); }
};
struct RunPoint {
  __device__ double operator()(const shot_run::RunScene& sc, int i) const { return shot_run::run_item(sc, i); }
};

// One block: each thread folds a strided share, then halves are merged with the same comparison.
__global__ void best_kernel(dpps::Buffers b) {
  __shared__ int best[2][kThreads];
  const int t = threadIdx.x, n = b.counters->n_cands;
  int mine[2] = {-1, -1};
  for (int i = t; i < n; i += blockDim.x) dpps::best_item(b.cands, i, mine);
  best[0][t] = mine[0];
  best[1][t] = mine[1];
  __syncthreads();
  for (int half = blockDim.x / 2; half > 0; half /= 2) {
    if (t < half) {
      best[0][t] = dpps::better(b.cands, best[0][t], best[0][t + half]);
      best[1][t] = dpps::better(b.cands, best[1][t], best[1][t + half]);
    }
    __syncthreads();
  }
  if (t == 0) {
    b.counters->best[0] = best[0][0];
    b.counters->best[1] = best[1][0];
  }
}

}  // namespace

struct CudaDpps::Impl {
  std::string name;
  int max_blocks = 1;
  cudaStream_t stream = nullptr;
  DeviceArray<dpps::Robot> robots;
  DeviceArray<dpps::Vec2> opps;
  DeviceArray<float> tb, g, lb;
  DeviceArray<double> s_stop;
  DeviceArray<dpps::Line> lines;
  DeviceArray<dpps::Bracket> br;
  DeviceArray<dpps::Hit> hit;
  DeviceArray<int> work;
  DeviceArray<dpps::CellOut> cells;
  DeviceArray<dpps::CandOut> cands;
  DeviceArray<dpps::Counters> counters;
  PinnedArray<dpps::Robot> up_robots;
  PinnedArray<dpps::Vec2> up_opps;
  PinnedArray<dpps::Counters> down_counters;
  PinnedArray<dpps::CandOut> down_cands;
  PinnedArray<dpps::CellOut> down_cells;
  // The shot search and the running points.
  DeviceArray<shot_run::Opponent> sr_opps;
  DeviceArray<shot_run::ZoneGrid> sr_zones;
  DeviceArray<double> sr_values;
  PinnedArray<shot_run::Opponent> up_sr_opps;
  PinnedArray<shot_run::ZoneGrid> up_sr_zones;
  PinnedArray<double> down_sr_values;

  Impl() {
    check(cudaSetDevice(0), "cudaSetDevice");
    cudaDeviceProp prop{};
    check(cudaGetDeviceProperties(&prop, 0), "cudaGetDeviceProperties");
    name = prop.name;
    max_blocks = std::max(1, prop.multiProcessorCount * 32);
    check(cudaStreamCreateWithFlags(&stream, cudaStreamNonBlocking), "cudaStreamCreate");
  }
  ~Impl() {
    if (stream) cudaStreamDestroy(stream);
  }

  template <class Item>
  void launch(const dpps::Scene& sc, const dpps::Buffers& b, int n, const char* what) {
    if (n <= 0) return;
    const int blocks = static_cast<int>(std::min<long long>((n + kThreads - 1) / kThreads, max_blocks));
    map_kernel<Item><<<blocks, kThreads, 0, stream>>>(sc, b, n);
    check(cudaGetLastError(), what);
  }

  // n items of host up through the pinned buffer; the device copy (nullptr when n is 0). The names
  // are the calls' in error messages.
  template <class T>
  T* upload(PinnedArray<T>& pinned, DeviceArray<T>& dev, const T* host, std::size_t n, const char* pin_name,
            const char* dev_name, const char* copy_name) {
    if (n == 0) return nullptr;
    std::memcpy(pinned.reserve(n, pin_name), host, n * sizeof(T));
    T* d = dev.reserve(n, dev_name);
    check(cudaMemcpyAsync(d, pinned.get(), n * sizeof(T), cudaMemcpyHostToDevice, stream), copy_name);
    return d;
  }

  // Item's value for items 0..n-1 of sc (its arrays already on the device), back in pinned memory.
  template <class Item, class Scene>
  const double* values(const Scene& sc, int n, const char* what) {
    if (n <= 0) {  // nothing to compute, but the uploads must be done before their buffers are reused
      check(cudaStreamSynchronize(stream), what);
      return nullptr;
    }
    const std::size_t N = n;
    double* dev = sr_values.reserve(N, "cudaMalloc values");
    double* host = down_sr_values.reserve(N, "cudaMallocHost values");
    // SBIP's stack is large: the search's block size.
    const int blocks = static_cast<int>(std::min<long long>((n + kSearchThreads - 1) / kSearchThreads, max_blocks));
    value_kernel<Scene, Item><<<blocks, kSearchThreads, 0, stream>>>(sc, dev, n);
    check(cudaGetLastError(), what);
    check(cudaMemcpyAsync(host, dev, N * sizeof(double), cudaMemcpyDeviceToHost, stream), "download values");
    check(cudaStreamSynchronize(stream), what);
    return host;
  }

  const double* shot_margins(const shot_run::ShotScene& host) {
    shot_run::ShotScene sc = host;
    sc.opps = upload(up_sr_opps, sr_opps, host.opps, static_cast<std::size_t>(host.n_opps),
                     "cudaMallocHost shot opponents", "cudaMalloc shot opponents", "upload shot opponents");
    return values<ShotRay>(sc, sc.count, "shot rays");
  }

  const double* run_scores(const shot_run::RunScene& host) {
    shot_run::RunScene sc = host;
    sc.opps = upload(up_sr_opps, sr_opps, host.opps, static_cast<std::size_t>(host.n_opps),
                     "cudaMallocHost run opponents", "cudaMalloc run opponents", "upload run opponents");
    sc.zones = upload(up_sr_zones, sr_zones, host.zones, static_cast<std::size_t>(host.n_zones),
                      "cudaMallocHost run zones", "cudaMalloc run zones", "upload run zones");
    return values<RunPoint>(sc, sc.points, "run points");
  }

  DppsDownload run(const dpps::Scene& host, bool want_cells) {
    const std::size_t S = host.speeds, D = host.directions, P = host.points, N = host.n_robots;
    const std::size_t tables = D * P * N, pairs = host.pairs(), n_cells = host.cells();
    // The scene's arrays up.
    dpps::Scene sc = host;
    sc.robots = nullptr;
    sc.opps = nullptr;
    if (N > 0) {
      std::memcpy(up_robots.reserve(N, "cudaMallocHost robots"), host.robots, N * sizeof(dpps::Robot));
      dpps::Robot* dev = robots.reserve(N, "cudaMalloc robots");
      check(cudaMemcpyAsync(dev, up_robots.get(), N * sizeof(dpps::Robot), cudaMemcpyHostToDevice, stream),
            "upload robots");
      sc.robots = dev;
    }
    const std::size_t n_opps = host.n_opps;
    if (n_opps > 0) {
      std::memcpy(up_opps.reserve(n_opps, "cudaMallocHost opponents"), host.opps, n_opps * sizeof(dpps::Vec2));
      dpps::Vec2* dev = opps.reserve(n_opps, "cudaMalloc opponents");
      check(cudaMemcpyAsync(dev, up_opps.get(), n_opps * sizeof(dpps::Vec2), cudaMemcpyHostToDevice, stream),
            "upload opponents");
      sc.opps = dev;
    }
    const dpps::Buffers b{tb.reserve(2 * S * P, "cudaMalloc ball tables"),
                          s_stop.reserve(2 * S, "cudaMalloc stops"),
                          lines.reserve(D, "cudaMalloc lines"),
                          g.reserve(tables, "cudaMalloc robot tables"),
                          lb.reserve(tables, "cudaMalloc cell bounds"),
                          br.reserve(pairs, "cudaMalloc brackets"),
                          hit.reserve(pairs, "cudaMalloc interceptions"),
                          work.reserve(pairs, "cudaMalloc search list"),
                          cells.reserve(n_cells, "cudaMalloc cells"),
                          cands.reserve(n_cells, "cudaMalloc candidates"),
                          counters.reserve(1, "cudaMalloc counters")};
    check(cudaMemsetAsync(b.counters, 0, sizeof(dpps::Counters), stream), "clear counters");

    launch<BallTable>(sc, b, static_cast<int>(2 * S * P), "ball tables");
    launch<Lines>(sc, b, static_cast<int>(D), "lines");
    launch<RobotTimes>(sc, b, static_cast<int>(tables), "robot tables");
    launch<LowerBounds>(sc, b, static_cast<int>(tables), "cell bounds");
    launch<Brackets>(sc, b, static_cast<int>(pairs), "brackets");
    launch<Prune>(sc, b, static_cast<int>(pairs), "prune");
    if (pairs > 0) {
      const int blocks = static_cast<int>(
          std::min<long long>((static_cast<long long>(pairs) + kSearchThreads - 1) / kSearchThreads, max_blocks));
      search_kernel<<<blocks, kSearchThreads, 0, stream>>>(sc, b);
      check(cudaGetLastError(), "search");
    }
    launch<Cells>(sc, b, static_cast<int>(n_cells), "cells");
    best_kernel<<<1, kThreads, 0, stream>>>(b);
    check(cudaGetLastError(), "best");

    // Down: the counters first (how many candidates), then that many, and the cells if asked for.
    dpps::Counters* cnt = down_counters.reserve(1, "cudaMallocHost counters");
    check(cudaMemcpyAsync(cnt, b.counters, sizeof(dpps::Counters), cudaMemcpyDeviceToHost, stream), "download counters");
    check(cudaStreamSynchronize(stream), "search stages");
    DppsDownload out;
    out.n_cands = cnt->n_cands;
    out.best[0] = cnt->best[0];
    out.best[1] = cnt->best[1];
    if (out.n_cands > 0) {
      const std::size_t n = out.n_cands;
      check(cudaMemcpyAsync(down_cands.reserve(n, "cudaMallocHost candidates"), b.cands, n * sizeof(dpps::CandOut),
                            cudaMemcpyDeviceToHost, stream),
            "download candidates");
    }
    if (want_cells && n_cells > 0) {
      check(cudaMemcpyAsync(down_cells.reserve(n_cells, "cudaMallocHost cells"), b.cells,
                            n_cells * sizeof(dpps::CellOut), cudaMemcpyDeviceToHost, stream),
            "download cells");
    }
    check(cudaStreamSynchronize(stream), "download");
    out.cands = down_cands.get();
    out.cells = want_cells ? down_cells.get() : nullptr;
    return out;
  }
};

CudaDpps::CudaDpps(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CudaDpps::~CudaDpps() = default;

std::unique_ptr<CudaDpps> CudaDpps::create(std::string& why_not) {
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess) {
    why_not = std::string("no GPU present (cudaGetDeviceCount: ") + cudaGetErrorString(e) + ")";
    cudaGetLastError();  // not sticky; clear it
    return nullptr;
  }
  if (count == 0) {
    why_not = "no GPU present (cudaGetDeviceCount: 0 devices)";
    return nullptr;
  }
  try {
    return std::unique_ptr<CudaDpps>(new CudaDpps(std::make_unique<Impl>()));
  } catch (const std::exception& ex) {
    why_not = ex.what();
    return nullptr;
  }
}

std::string CudaDpps::device_name() const { return impl_->name; }

DppsDownload CudaDpps::run(const dpps::Scene& scene, bool want_cells) { return impl_->run(scene, want_cells); }

const double* CudaDpps::shot_margins(const shot_run::ShotScene& scene) { return impl_->shot_margins(scene); }

const double* CudaDpps::run_scores(const shot_run::RunScene& scene) { return impl_->run_scores(scene); }

}  // namespace tiki::gpu_search::detail
