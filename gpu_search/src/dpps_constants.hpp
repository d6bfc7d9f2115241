// The pass search's numbers, in one home for every path: the exact reference, the CPU backend and
// the GPU stages (dpps_steps.hpp, compiled by nvcc as well: C++17, constants only).
#pragma once

#include "tiki/model/hd.hpp"

namespace tiki::gpu_search::dpps {

// s, "no interception": model's never (finite, so that GPU code compares it without special cases).
inline constexpr double kNever = model::never<double>();
inline constexpr float kNeverF = model::never<float>();

// m, the grid of distances s along a direction that the tables hold: 0.07 and 0.15 m were slower.
inline constexpr double kCell = 0.1;
// m, longer than any line across a field (a line is followed until it leaves the field).
inline constexpr double kLineMax = 1e3;
// s, taken off every bound from the float tables: their rounding (times up to t_max in float,
// with the closed forms' few operations), on the conservative side.
inline constexpr float kSlack = 2e-4f;
// s, what every path resolves an interception to: model::SbipLimitsT's default eps, so that the
// CPU's regula falsi, the GPU's SBIP and the exact reference end equally close to a crossing.
inline constexpr double kTol = 5e-5;
// s, added past a time one search found before another relies on it: twice kTol (either end).
inline constexpr double kBoundMargin = 2 * kTol;
// m: a cell this close to the reach circle or the drift point has no slope bound (the reach
// time is not continuous there, model/robot_motion.hpp).
inline constexpr double kClear = 1e-3;

// The CPU backend's refinement (step 4 of gpu_search/README.md):
// m, cells this close to a robot are searched (the reach time may dip and rise again in them), not
// bracketed; 0.2 and 0.4 m were slower.
inline constexpr float kNear = 0.3f;
// s, SBIP's leaf in the cells it must search: 1 ms breaks the 1 ms agreement, 0.5 ms gains nothing.
inline constexpr double kCoarseEps = 2.5e-4;

}  // namespace tiki::gpu_search::dpps
