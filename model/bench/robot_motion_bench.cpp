// Nanoseconds per robot arrival time (time_to_reach, float and double), per time_to_stop_at and per
// Trajectory2D::make, over a fixed set of random scenes (one call per benchmark iteration).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "tiki/model/robot_motion.hpp"

namespace {

using tiki::model::RobotParamsT;
using tiki::model::Vec2T;

template <class T>
struct Scenes {
  std::vector<Vec2T<T>> p0, v0, target;
  Scenes() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> x(-6, 6), y(-4.5, 4.5), v(-2.5, 2.5);
    for (int i = 0; i < kCount; ++i) {
      p0.push_back({T(x(rng)), T(y(rng))});
      v0.push_back({T(v(rng)), T(v(rng))});
      target.push_back({T(x(rng)), T(y(rng))});
    }
  }
  static constexpr int kCount = 4096;  // a power of two: the index wraps with a mask
};

template <class T>
void BM_TimeToReach(benchmark::State& state) {
  const Scenes<T> s;
  const RobotParamsT<T> r{};
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tiki::model::time_to_reach(r, s.p0[i], s.v0[i], s.target[i]));
    i = (i + 1) & (Scenes<T>::kCount - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void BM_TimeToStopAt(benchmark::State& state) {
  const Scenes<T> s;
  const RobotParamsT<T> r{};
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tiki::model::time_to_stop_at(r, s.p0[i], s.v0[i], s.target[i]));
    i = (i + 1) & (Scenes<T>::kCount - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void BM_Trajectory2DMake(benchmark::State& state) {
  const Scenes<T> s;
  const RobotParamsT<T> r{};
  int i = 0;
  for (auto _ : state) {
    auto tr = tiki::model::Trajectory2D<T>::make(r, s.p0[i], s.v0[i], s.target[i]);
    benchmark::DoNotOptimize(tr);
    i = (i + 1) & (Scenes<T>::kCount - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void BM_Trajectory2DPosition(benchmark::State& state) {
  const Scenes<T> s;
  const RobotParamsT<T> r{};
  std::vector<tiki::model::Trajectory2D<T>> trs;
  for (int k = 0; k < 256; ++k)
    trs.push_back(tiki::model::Trajectory2D<T>::make(r, s.p0[k], s.v0[k], s.target[k]));
  int i = 0;
  T t = T(0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(trs[i].position(t));
    i = (i + 1) & 255;
    t = t > T(3) ? T(0) : t + T(0.01);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_TimeToReach<float>);
BENCHMARK(BM_TimeToReach<double>);
BENCHMARK(BM_TimeToStopAt<float>);
BENCHMARK(BM_TimeToStopAt<double>);
BENCHMARK(BM_Trajectory2DMake<float>);
BENCHMARK(BM_Trajectory2DMake<double>);
BENCHMARK(BM_Trajectory2DPosition<double>);

}  // namespace

BENCHMARK_MAIN();
