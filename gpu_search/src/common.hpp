// Internal helpers shared by the backends: checking the input, filling a cell's verdict and
// collecting candidates.
#pragma once

#include <algorithm>
#include <cmath>

#include "dpps_constants.hpp"
#include "tiki/gpu_search/pass_search.hpp"

namespace tiki::gpu_search::detail {

using dpps::kNever;

// Without cells a first opponent later than this after the teammate changes neither the verdict
// nor the score (the margin feature saturates), and a search need not look that far: every
// backend then reports none (kNever). The margin covers the searches' resolution.
inline double opp_horizon(const PassSearchInput& in) {
  return std::max(in.margin_cap, in.margin_threshold) + dpps::kBoundMargin;
}
inline double reported_opp_t(const PassSearchInput& in, double t, double opp_t) {
  return !in.want_cells && opp_t >= t + opp_horizon(in) ? kNever : opp_t;
}

// Throws std::invalid_argument naming what no world state or configuration can hold (non-finite
// or absurd numbers, more than 16 robots a team, an empty grid): every backend's search calls it.
void check_input(const PassSearchInput& in);
void check_input(const ShotInput& in);  // the same for the shot search ...
void check_input(const RunInput& in);   // ... and the running points (a zone, the step, ...)

// Writes the verdict for one (kind, direction, speed) and, when feasible, returns its candidate.
inline bool finish_cell(const PassSearchInput& in, Kind kind, int d, int s, int mate_id,
                        double mate_t, Vec2 point, double opp_t, Cell& cell, Candidate& cand) {
  cell = Cell{};
  cell.opp_t = static_cast<float>(opp_t);
  if (mate_id < 0) return false;
  cell.mate_id = static_cast<std::int16_t>(mate_id);
  cell.mate_t = static_cast<float>(mate_t);
  cell.point_x = static_cast<float>(point.x);
  cell.point_y = static_cast<float>(point.y);
  cell.margin = static_cast<float>(opp_t - mate_t);
  cell.feasible = opp_t - mate_t > in.margin_threshold;
  if (!cell.feasible) return false;
  const double angle = in.grid.direction(d);
  cand = Candidate{};
  cand.kind = kind;
  cand.dir = d;
  cand.speed = s;
  cand.angle = angle;
  cand.kick_speed = in.grid.speed(s);
  cand.mate_id = mate_id;
  cand.t = mate_t;
  cand.point = point;
  cand.opp_t = reported_opp_t(in, mate_t, opp_t);
  cand.features = features_at(in, point, Vec2{std::cos(angle), std::sin(angle)}, mate_t, opp_t);
  cand.score = score_of(in.weights, cand.features);
  return true;
}

// Picks the best flat and chip from out.feasible.
inline void pick_best(PassSearchResult& out) {
  out.best_flat.reset();
  out.best_chip.reset();
  for (const Candidate& c : out.feasible) {
    auto& best = c.kind == Kind::flat ? out.best_flat : out.best_chip;
    if (!best || c.score > best->score) best = c;
  }
}

}  // namespace tiki::gpu_search::detail
