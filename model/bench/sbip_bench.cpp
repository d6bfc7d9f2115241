// Nanoseconds per SBIP (flat and chip, float and double) on random scenes, next to the reference a
// naive search uses: stepping time in 1 ms steps until the robot is early (same scenes, same run).
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "tiki/model/sbip.hpp"

using namespace tiki::model;

namespace {

template <class T>
struct Scene {
  InterceptorT<T> robot;
  Vec2T<T> origin;
  T speed, angle;
};

template <class T>
const std::vector<Scene<T>>& scenes() {
  static const std::vector<Scene<T>> s = [] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> x(-5, 5), y(-4, 4), a(-3.14, 3.14), v(1, 6.5), w(-1.5, 1.5);
    std::vector<Scene<T>> out(1024);
    for (auto& sc : out) {
      sc.robot.pos = {T(x(rng)), T(y(rng))};
      sc.robot.vel = {T(w(rng)), T(w(rng))};
      sc.origin = {T(x(rng) * 0.7), T(y(rng) * 0.7)};
      sc.speed = T(v(rng));
      sc.angle = T(a(rng));
    }
    return out;
  }();
  return s;
}

template <class T>
FlatBallT<T> flat(const BallParamsT<T>& b, const Scene<T>& sc) {
  return FlatBallT<T>::kick(b, sc.origin, sc.speed, sc.angle);
}
template <class T>
ChipBallT<T> chip(const BallParamsT<T>& b, const Scene<T>& sc) {
  return ChipBallT<T>::kick(b, sc.origin, sc.speed, T(0.7), sc.angle);
}

template <class T, bool Chip>
void BM_Sbip(benchmark::State& state) {
  const BallParamsT<T> b = BallParams{}.as<T>();
  const SbipLimitsT<T> lim;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& sc = scenes<T>()[i++ & 1023];
    if constexpr (Chip) {
      benchmark::DoNotOptimize(sbip(chip(b, sc), b, sc.robot, lim));
    } else {
      benchmark::DoNotOptimize(sbip(flat(b, sc), b, sc.robot, lim));
    }
  }
}

// The reference: 1 ms time steps (coarser than SBIP's 0.05 ms, and it may skip short windows).
template <class T>
void BM_Reference1msFlat(benchmark::State& state) {
  const BallParamsT<T> b = BallParams{}.as<T>();
  const SbipLimitsT<T> lim;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& sc = scenes<T>()[i++ & 1023];
    const auto ball = flat(b, sc);
    const T reach = sc.robot.reach(b);
    T found = never<T>();
    for (T t = 0; t < lim.t_max; t += T(0.001)) {
      const Vec2T<T> p = ball.position(t);
      if (!lim.field.inside(p)) break;
      if (!lim.field.in_defense_area(p) && sbip_detail::robot_time(sc.robot, reach, p) <= t) {
        found = t;
        break;
      }
    }
    benchmark::DoNotOptimize(found);
  }
}

}  // namespace

BENCHMARK(BM_Sbip<float, false>)->Name("BM_SbipFlat<float>");
BENCHMARK(BM_Sbip<double, false>)->Name("BM_SbipFlat<double>");
BENCHMARK(BM_Sbip<float, true>)->Name("BM_SbipChip<float>");
BENCHMARK(BM_Sbip<double, true>)->Name("BM_SbipChip<double>");
BENCHMARK(BM_Reference1msFlat<float>);
BENCHMARK(BM_Reference1msFlat<double>);
// main() is in robot_motion_bench.cpp (one program for all of model/).
