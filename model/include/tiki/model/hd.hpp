// Marks functions usable both on the host and inside CUDA kernels.
#pragma once

#if defined(__CUDACC__)
#define TIKI_HD __host__ __device__
#else
#define TIKI_HD
#endif

namespace tiki::model {

// "Never": a time far beyond any game, finite so that GPU code can compare it without special cases.
template <class T>
TIKI_HD constexpr T never() {
  return T(1e9);
}

template <class T>
TIKI_HD constexpr T clamp(T v, T lo, T hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

template <class T>
TIKI_HD constexpr T min_of(T a, T b) {
  return a < b ? a : b;
}

template <class T>
TIKI_HD constexpr T max_of(T a, T b) {
  return a > b ? a : b;
}

}  // namespace tiki::model
