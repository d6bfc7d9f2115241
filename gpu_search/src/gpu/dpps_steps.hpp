// The pass search (DPPS) as a sequence of stages, each a pure map over independent items. The CUDA
// backend runs every stage as one kernel (a thread per item, grid-stride); the emulated backend
// runs the same item functions in host loops, in the same order. Only buffers and launches differ.
//
// Stages (items in brackets; r: robot, ours first, then theirs; the passer is not among them):
//  1. ball tables [kind, speed, k]: the ball's time at s_k = k * kCell along its line, s_stop.
//  2. lines [direction]: the line's exit from the field, its grid points, the defense areas on it.
//     robot tables [direction, k, r]: robot_time to the grid point o + u s_k.
//  3. cell bounds [direction, k, r]: a lower bound of robot_time over [s_k, s_k+1] (SBIP's
//     distance and slope bounds), -1 where none holds.
//  4. brackets [kind, direction, speed, r]: lbt, the ball's time at the first cell not proven late
//     (the robot cannot intercept earlier), and ub, the ball's time at the first grid point (or the
//     stop) where the robot is early and may touch it (its interception is no later).
//  5. interceptions [kind, direction, speed, r]: a robot whose lbt exceeds its team's best ub
//     cannot be first (prune, which also lists the others); the others by SBIP inside
//     [lbt, team ub] (search). Without cells also a teammate that cannot beat the opponents' ub
//     by the threshold, and an opponent where no teammate can intercept or that comes later
//     than the teammates' ub plus the horizon.
//  6. cells [kind, direction, speed]: first teammate and opponent, margin, verdict; feasible cells
//     get their features and score and are appended to the candidates.
//  7. best: the best flat and chip candidate (score, ties to the lowest cell index).
//
// C++17 and model/ only (nvcc compiles it); physics only through model/'s functions.
#pragma once

#include <cmath>
#include <cstdint>

#include "../dpps_constants.hpp"
#include "../scoring_hd.hpp"
#include "tiki/model/sbip.hpp"

namespace tiki::gpu_search::dpps {

using model::Vec2;
namespace sd = model::sbip_detail;

struct Robot {
  model::Interceptor ic;
  double reach;  // m, robot radius + ball radius
  int id;
};

// Everything a search reads; the pointers are host or device memory, as the runner needs.
struct Scene {
  model::BallParams ball;
  model::Field field;
  Vec2 origin;
  int directions;
  double dir_from, dir_span;
  int speeds;
  double speed_min, speed_max;
  bool flat, chip;
  double chip_elevation;
  double margin_threshold, margin_cap, t_max;
  bool lean;       // no cells wanted: only what feasible passes need is searched (stage 5)
  double horizon;  // s, an opponent this long after the teammate changes nothing (opp_horizon)
  scoring::Weights weights;
  double shadow_radius;  // m, an opponent's shadow in the open angle (robot + ball)
  const Robot* robots;   // n_mates of ours, then theirs
  int n_robots, n_mates;
  const Vec2* opps;      // every opponent's position (the open angle)
  int n_opps;
  int points;            // grid points per line (the longest line's cells + 1)

  // As Grid::direction and Grid::speed.
  TIKI_HD double direction(int d) const { return dir_from + dir_span * d / directions; }
  TIKI_HD double speed(int s) const {
    return speeds > 1 ? speed_min + (speed_max - speed_min) * s / (speeds - 1) : speed_min;
  }
  TIKI_HD bool kind_on(int kind) const { return kind == 0 ? flat : chip; }
  TIKI_HD int cells() const { return 2 * directions * speeds; }
  TIKI_HD int pairs() const { return cells() * n_robots; }  // (kind, direction, speed, robot)
};

struct Line {
  Vec2 u;          // unit direction
  double s_exit;   // m, where it leaves the field
  int kd;          // cells on it: 0..kd-1 (grid points 0..kd)
  int ndef;        // defense areas crossed, as [def_a, def_b] in s
  double def_a[2], def_b[2];
};

struct Bracket {
  double ub;  // s, the robot intercepts no later (kNever: no bound)
  float lbt;  // s, nor earlier
  int cell;   // the cell lbt starts, -1: it never intercepts
};

struct Hit {
  double t;  // s (kNever: none)
  Vec2 point;
};

// A cell's verdict, as Cell (pass_search.hpp).
struct CellOut {
  std::int16_t mate_id = -1;
  bool feasible = false;
  float mate_t = kNeverF;
  float point_x = 0, point_y = 0;
  float opp_t = kNeverF;
  float margin = 0;
};

struct CandOut {
  int cell;  // (kind * directions + dir) * speeds + speed
  int kind, dir, speed;
  int mate_id;
  double t;
  Vec2 point;
  double opp_t;
  scoring::Features features;
  double score;
};

struct Counters {
  int n_work;   // stage 5's searches
  int n_cands;  // feasible cells
  int best[2];  // candidate slot of the best flat and chip, -1: none
};

struct Buffers {
  float* tb;         // [kind][speed][point]: ball time at s_k
  double* s_stop;    // [kind][speed]
  Line* lines;       // [direction]
  float* g;          // [direction][point][robot]: robot_time
  float* lb;         // [direction][point][robot]: lower bound over the cell from the point on
  Bracket* br;       // [kind][direction][speed][robot]
  Hit* hit;          // [kind][direction][speed][robot]
  int* work;         // pairs to search (stage 5)
  CellOut* cells;    // [kind][direction][speed]
  CandOut* cands;    // feasible cells, n_cands of them, in no particular order
  Counters* counters;
};

// ---- helpers ----

struct Pair {
  int kind, d, j, r;
};
TIKI_HD inline Pair decode_pair(const Scene& sc, int i) {
  const int n = sc.n_robots, s = sc.speeds;
  return {i / (n * s * sc.directions), (i / (n * s)) % sc.directions, (i / n) % s, i % n};
}

TIKI_HD inline model::FlatBall flat_kick(const Scene& sc, Vec2 origin, int j, double angle) {
  return model::FlatBall::kick(sc.ball, origin, sc.speed(j), angle);
}
TIKI_HD inline model::ChipBall chip_kick(const Scene& sc, Vec2 origin, int j, double angle) {
  return model::ChipBall::kick(sc.ball, origin, sc.speed(j), sc.chip_elevation, angle);
}
TIKI_HD inline double stop_distance(const model::FlatBall& b) { return b.s_stop; }
TIKI_HD inline double stop_distance(const model::ChipBall& b) { return b.s_stop(); }
TIKI_HD inline double stop_time(const model::FlatBall& b) { return b.t_stop; }
TIKI_HD inline double stop_time(const model::ChipBall& b) { return b.t_stop(); }
TIKI_HD inline double height_at(const model::FlatBall&, double) { return 0.0; }
TIKI_HD inline double height_at(const model::ChipBall& b, double t) { return b.height(t); }

TIKI_HD inline bool in_defense(const Line& l, double s) {
  for (int a = 0; a < l.ndef; ++a)
    if (l.def_a[a] <= s && s <= l.def_b[a]) return true;
  return false;
}
// Cell k lies wholly inside a defense area (no non-keeper may touch the ball there).
TIKI_HD inline bool cell_in_defense(const Line& l, int k) {
  const double end = model::min_of((k + 1) * kCell, l.s_exit);
  for (int a = 0; a < l.ndef; ++a)
    if (l.def_a[a] <= k * kCell && l.def_b[a] >= end) return true;
  return false;
}

// The best upper bound of the robot's team (pair i's kind, direction, speed).
TIKI_HD inline double team_ub(const Scene& sc, const Buffers& b, int i) {
  const int r = i % sc.n_robots, base = i - r;
  const bool mate = r < sc.n_mates;
  const int q0 = mate ? 0 : sc.n_mates, q1 = mate ? sc.n_mates : sc.n_robots;
  double ub = kNever;
  for (int q = q0; q < q1; ++q) ub = model::min_of(ub, b.br[base + q].ub);
  return ub;
}

// ---- 1. ball tables [kind, speed, k] ----

TIKI_HD inline void ball_table_item(const Scene& sc, const Buffers& b, int i) {
  const int P = sc.points, kind = i / (sc.speeds * P), j = (i / P) % sc.speeds, k = i % P;
  double t, s_stop;
  if (kind == 0) {
    const model::FlatBall f = flat_kick(sc, {}, j, 0.0);
    t = f.time_at_distance(k * kCell);
    s_stop = stop_distance(f);
  } else {
    const model::ChipBall c = chip_kick(sc, {}, j, 0.0);
    t = c.time_at_distance(k * kCell);
    s_stop = stop_distance(c);
  }
  b.tb[i] = static_cast<float>(t);
  if (k == 0) b.s_stop[kind * sc.speeds + j] = s_stop;
}

// ---- 2. lines [direction], robot tables [direction, k, robot] ----

TIKI_HD inline void line_item(const Scene& sc, const Buffers& b, int d) {
  const double angle = sc.direction(d);
  Line l;
  l.u = {std::cos(angle), std::sin(angle)};
  l.s_exit = sc.field.exit_distance(sc.origin, l.u, kLineMax);
  l.kd = model::min_of(sc.points - 1, static_cast<int>(std::ceil(l.s_exit / kCell)));
  l.ndef = 0;
  for (int a = 0; a < 2; ++a) {
    const model::RectT<double> area = a == 0 ? sc.field.our_defense_area() : sc.field.their_defense_area();
    double s0 = 0, s1 = 0;
    if (area.clip(sc.origin, l.u, kLineMax, s0, s1)) {
      l.def_a[l.ndef] = s0;
      l.def_b[l.ndef] = s1;
      ++l.ndef;
    }
  }
  b.lines[d] = l;
}

TIKI_HD inline void robot_time_item(const Scene& sc, const Buffers& b, int i) {
  const int n = sc.n_robots, d = i / (sc.points * n), k = (i / n) % sc.points;
  const Line& l = b.lines[d];
  const Robot& R = sc.robots[i % n];
  float g = kNeverF;
  if (k <= l.kd) g = static_cast<float>(sd::robot_time(R.ic, R.reach, sc.origin + l.u * (k * kCell)));
  b.g[i] = g;
}

// ---- 3. cell lower bounds [direction, k, robot] ----

TIKI_HD inline void lower_bound_item(const Scene& sc, const Buffers& b, int i) {
  const int n = sc.n_robots, d = i / (sc.points * n), k = (i / n) % sc.points;
  const Line& l = b.lines[d];
  const Robot& R = sc.robots[i % n];
  float lb = -1.0f;
  if (k < l.kd) {
    const model::Interceptor& ic = R.ic;
    const Vec2 pa = sc.origin + l.u * (k * kCell), pb = sc.origin + l.u * ((k + 1) * kCell);
    // As SBIP's first_in prunes: only where the cell keeps out of the reach circle.
    if (model::distance_to_segment(ic.pos, pa, pb) > R.reach + kClear) {
      const Vec2 drift = ic.pos + ic.vel * ic.params.reaction_time;
      const double dist = model::distance_to_segment(drift, pa, pb) - R.reach;
      const double speed0 = ic.vel.norm();
      // Reaction time, then straight onto the segment at full acceleration.
      double bound = ic.params.reaction_time + sd::min_time_for_distance(ic.params, speed0, dist);
      if (dist > kClear) {  // slope bound between the ends, off the drift point
        const double slope = sd::robot_time_slope(ic.params, speed0, dist);
        bound = model::max_of(bound, 0.5 * (double(b.g[i]) + double(b.g[i + n]) - slope * kCell));
      }
      lb = static_cast<float>(bound) - kSlack;
    }
  }
  b.lb[i] = lb;
}

// ---- 4. brackets [kind, direction, speed, robot] ----

template <class Ball>
TIKI_HD Bracket bracket_on(const Scene& sc, const Buffers& b, const Ball& ball, const Pair& p) {
  const int n = sc.n_robots, P = sc.points;
  const Line& l = b.lines[p.d];
  const Robot& R = sc.robots[p.r];
  const float* tb = b.tb + (p.kind * sc.speeds + p.j) * P;
  const double s_stop = b.s_stop[p.kind * sc.speeds + p.j];
  const double s_end = model::min_of(s_stop, l.s_exit);
  const int k_end = model::min_of(l.kd, static_cast<int>(std::ceil(s_end / kCell)));
  const bool keeper = R.ic.keeper;
  // A cell whose bound exceeds the ball's time at its far end is late all along.
  int k0 = 0;
  for (; k0 < k_end; ++k0) {
    if (!keeper && cell_in_defense(l, k0)) continue;
    const float far = (k0 + 1) * kCell >= s_stop ? kNeverF : tb[k0 + 1];  // past the stop it waits
    if (b.lb[(p.d * P + k0) * n + p.r] <= far) break;
  }
  Bracket out{kNever, kNeverF, -1};
  if (k0 >= k_end) return out;
  out.lbt = tb[k0];
  out.cell = k0;
  // The first grid point where the robot is early and may touch the ball (checked in double).
  for (int k = k0; k <= l.kd && k * kCell <= s_end; ++k) {
    if (tb[k] > sc.t_max) break;
    if (b.g[(p.d * P + k) * n + p.r] > tb[k]) continue;
    if (!keeper && in_defense(l, k * kCell)) continue;
    const double t = ball.time_at_distance(k * kCell);
    if (t > sc.t_max || height_at(ball, t) > R.ic.params.height) continue;
    if (sd::robot_time(R.ic, R.reach, ball.position(t)) <= t) {
      out.ub = t;
      break;
    }
  }
  // Else the ball waiting where it stops (no earlier than any grid point before it).
  if (out.ub >= kNever && s_stop <= l.s_exit) {
    const Vec2 q = ball.position(stop_time(ball));
    if (keeper || !sc.field.in_defense_area(q)) {
      const double t = model::max_of(stop_time(ball), sd::robot_time(R.ic, R.reach, q));
      if (t <= sc.t_max) out.ub = t;
    }
  }
  return out;
}

TIKI_HD inline void bracket_item(const Scene& sc, const Buffers& b, int i) {
  const Pair p = decode_pair(sc, i);
  Bracket out{kNever, kNeverF, -1};
  if (sc.kind_on(p.kind)) {
    const double angle = sc.direction(p.d);
    out = p.kind == 0 ? bracket_on(sc, b, flat_kick(sc, sc.origin, p.j, angle), p)
                      : bracket_on(sc, b, chip_kick(sc, sc.origin, p.j, angle), p);
  }
  b.br[i] = out;
}

// ---- 5. interceptions [kind, direction, speed, robot] ----

// The best upper bound of the other team (pair i's kind, direction, speed), and whether any of
// its robots can intercept at all.
TIKI_HD inline double other_ub(const Scene& sc, const Buffers& b, int i, bool& any) {
  const int r = i % sc.n_robots, base = i - r;
  const bool mate = r < sc.n_mates;
  const int q0 = mate ? sc.n_mates : 0, q1 = mate ? sc.n_robots : sc.n_mates;
  double ub = kNever;
  any = false;
  for (int q = q0; q < q1; ++q) {
    ub = model::min_of(ub, b.br[base + q].ub);
    any = any || b.br[base + q].cell >= 0;
  }
  return ub;
}

// Clears the pair's hit; true when the robot could still be its team's first (search it) and,
// without cells, matter to a feasible pass.
TIKI_HD inline bool prune_item(const Scene& sc, const Buffers& b, int i) {
  b.hit[i] = {kNever, {}};
  const Bracket br = b.br[i];
  if (br.cell < 0) return false;
  // (the robot holding the team's bound has lbt <= ub: it is always searched)
  if (double(br.lbt) > team_ub(sc, b, i) + 1e-6) return false;
  if (!sc.lean) return true;
  // (lbt less the tables' rounding: the robot's interception is no earlier)
  const double lbt = double(br.lbt) - kSlack;
  bool any = false;
  const double ub = other_ub(sc, b, i, any);
  if (i % sc.n_robots < sc.n_mates) return lbt < ub - sc.margin_threshold;  // else the pass is lost
  return any && lbt <= ub + sc.horizon;  // else no pass, or this opponent changes nothing
}

template <class Ball>
TIKI_HD Hit search_on(const Scene& sc, const Ball& ball, const Robot& R, const Bracket& br, double ub) {
  model::SbipLimitsT<double> lim;
  lim.field = sc.field;
  lim.t_max = sc.t_max;
  lim.eps = kTol;
  sd::Intervals<double> iv = sd::allowed(ball, R.ic, lim);
  const double lo = ball.time_at_distance(br.cell * kCell);
  const double hi = ub < kNever ? ub + kBoundMargin : kNever;
  iv.keep(&lo, &hi, 1);
  const model::SbipResultT<double> res = sd::first_over(ball, R.ic, R.reach, iv, kTol);
  Hit h{kNever, {}};
  if (res.found) h = {res.t, res.point};
  // A window at the bound shorter than SBIP's resolution: the bound itself is an interception.
  if (br.ub < h.t) h = {br.ub, ball.position(br.ub)};
  return h;
}

TIKI_HD inline void search_item(const Scene& sc, const Buffers& b, int i) {
  const Pair p = decode_pair(sc, i);
  const Bracket br = b.br[i];
  const Robot& R = sc.robots[p.r];
  const double ub = team_ub(sc, b, i), angle = sc.direction(p.d);
  b.hit[i] = p.kind == 0 ? search_on(sc, flat_kick(sc, sc.origin, p.j, angle), R, br, ub)
                         : search_on(sc, chip_kick(sc, sc.origin, p.j, angle), R, br, ub);
}

// ---- 6. cells [kind, direction, speed] ----

// Writes the verdict (as detail::finish_cell); true and the candidate when feasible.
TIKI_HD inline bool cell_item(const Scene& sc, const Buffers& b, int c, CandOut& cand) {
  const Hit* h = b.hit + static_cast<long long>(c) * sc.n_robots;
  int mate = -1;
  double mate_t = kNever, opp_t = kNever;
  for (int q = 0; q < sc.n_mates; ++q) {
    if (h[q].t < mate_t) {
      mate_t = h[q].t;
      mate = q;
    }
  }
  for (int q = sc.n_mates; q < sc.n_robots; ++q) opp_t = model::min_of(opp_t, h[q].t);
  CellOut cell;
  cell.opp_t = static_cast<float>(opp_t);
  if (mate >= 0) {
    cell.mate_id = static_cast<std::int16_t>(sc.robots[mate].id);
    cell.mate_t = static_cast<float>(mate_t);
    cell.point_x = static_cast<float>(h[mate].point.x);
    cell.point_y = static_cast<float>(h[mate].point.y);
    cell.margin = static_cast<float>(opp_t - mate_t);
    cell.feasible = opp_t - mate_t > sc.margin_threshold;
  }
  b.cells[c] = cell;
  if (!cell.feasible) return false;
  const int S = sc.speeds;
  const double angle = sc.direction((c / S) % sc.directions);
  cand.cell = c;
  cand.kind = c / (S * sc.directions);
  cand.dir = (c / S) % sc.directions;
  cand.speed = c % S;
  cand.mate_id = sc.robots[mate].id;
  cand.t = mate_t;
  cand.point = h[mate].point;
  cand.opp_t = opp_t;
  cand.features = scoring::features_at(sc.field, scoring::Points{sc.opps}, sc.n_opps, sc.shadow_radius,
                                       sc.margin_cap, h[mate].point, Vec2{std::cos(angle), std::sin(angle)},
                                       mate_t, opp_t);
  cand.score = scoring::score_of(sc.weights, cand.features);
  return true;
}

// ---- 7. best ----

// The better of candidate slots x and y (-1: none): higher score, then the lower cell index, so
// that any order of reduction gives the same answer.
TIKI_HD inline int better(const CandOut* c, int x, int y) {
  if (x < 0) return y;
  if (y < 0) return x;
  if (c[x].score != c[y].score) return c[x].score > c[y].score ? x : y;
  return c[x].cell < c[y].cell ? x : y;
}

// Folds candidate slot i into best[kind].
TIKI_HD inline void best_item(const CandOut* c, int i, int* best) {
  best[c[i].kind] = better(c, best[c[i].kind], i);
}

}  // namespace tiki::gpu_search::dpps
