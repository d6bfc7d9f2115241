// The exact CPU backend (DESIGN.md §7). Per direction, every speed sends the ball down the same
// line, so each robot's reach time is tabulated once on a grid of distances s along it (one
// vectorised loop along the line per robot), with a per-cell lower bound (distance and slope
// bounds, as SBIP prunes with). A ball's time at s depends on neither the direction nor the
// robot: one table per (kind, speed), kept between searches. A cell whose lower bound exceeds the
// ball's time at its far end is safe for that speed and every faster one, so one pointer per robot
// moves outward over the speeds; the ball's time at it bounds the robot's interception, and a
// robot whose bound cannot beat its team's best is left where it is. The first teammate and
// opponent are resolved in the order of these bounds (the slower ball's winner first); only they
// are refined inside the bracketing cell, from the robot's last crossing at a slower speed on:
// regula falsi where f = reach time - ball time is smooth and changes sign, a chord test where
// both ends are late, SBIP's branch and bound (at a 0.25 ms leaf) where f may dip and rise again
// (within kNear of the robot, over a chip's landing) or nothing else settles the cell. Without
// cells only what the feasible passes need is resolved (firsts()). gpu_search/README.md names the
// phases.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "common.hpp"
#include "dpps_constants.hpp"
#include "gpu/shot_run_host.hpp"
#include "pool.hpp"
#include "tiki/model/sbip.hpp"

namespace tiki::gpu_search {
namespace {

using model::ChipBall;
using model::FlatBall;
using model::Interceptor;
using model::max_of;
namespace sd = model::sbip_detail;
using dpps::kCell;
using dpps::kCoarseEps;
using dpps::kNear;
using dpps::kNever;
using dpps::kNeverF;
using dpps::kSlack;
using dpps::kTol;

// The two table loops in AVX2 where the CPU has it (resolved once at load), SSE2 otherwise. The
// clone is chosen by the processor's features (x86-64-v3: AVX2, FMA, ...); "arch=haswell" would
// be chosen by its model, never on AMD processors.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define TIKI_DPPS_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define TIKI_DPPS_CLONES
#endif

// ---- the tables: model/'s float functions in loops along a line, vectorised ----
// (omp simd, with -fopenmp-simd: model/'s closed forms have several cases, which GCC's
// vectoriser if-converts only in loops marked so.)

// robot_time (sbip_detail) of robot r to the points o + u s_k, s_k = k kCell, k < m. WithinLimit:
// the robot is no faster than its limit (model/'s time_to_reach then skips the braking to it).
template <bool WithinLimit>
TIKI_DPPS_CLONES void robot_time_line(const sd::RobotTimeT<float>& rt, float ox, float oy, float ux, float uy,
                                      int m, float* out) {
  const sd::RobotTimeT<float> r = rt;  // (a local copy: nothing in the loop can change it)
#pragma omp simd
  for (int k = 0; k < m; ++k) {
    const float s = static_cast<float>(k) * static_cast<float>(kCell);
    out[k] = r.template at<WithinLimit>({ox + ux * s, oy + uy * s});
  }
}

// Lower bound of a robot's reach time over the cells [s_k, s_k + kCell], k < m, from its values
// at their ends (g[k], g[k + 1]) and the robot's offsets along and off the line (aq, pq for its
// drift point, ap, pp for itself): -1 where the bound does not hold (the cell passes within reach
// of the robot or over its drift point), +inf where the robot may not touch the ball at all (a
// non-keeper in a cell inside a defense area: blocked[k]); close = 1 where the cell passes within
// kNear of either, which sends that cell to SBIP's search. v0: the robot's speed, ks:
// robot_time_slope_k's.
TIKI_DPPS_CLONES void lower_bound_line(const model::RobotParamsF& params, float reach, float v0, float ks, float aq,
                                       float pq, float ap, float pp, int m, const float* g,
                                       const unsigned char* blocked, float* out, float* close, float* slope_out) {
  const model::RobotParamsF p = params;
  const float ds = static_cast<float>(kCell), clear_by = static_cast<float>(dpps::kClear);
#pragma omp simd
  for (int k = 0; k < m; ++k) {
    const float s0 = static_cast<float>(k) * ds, s1 = s0 + ds;
    const float eq = max_of(0.0f, max_of(s0 - aq, aq - s1));
    const float ep = max_of(0.0f, max_of(s0 - ap, ap - s1));
    const float dq = std::sqrt(pq * pq + eq * eq) - reach;
    const float dp = std::sqrt(pp * pp + ep * ep);
    // SBIP's two bounds: the reaction time, then straight onto the segment at full acceleration;
    // the slope bound between the ends.
    const float b1 = p.reaction_time + sd::min_time_for_distance(p, v0, max_of(dq, 0.0f));
    const float slope = sd::robot_time_slope(p, v0, max_of(dq, 1e-6f), ks);
    slope_out[k] = slope;
    const float b2 = dq > 0.0f ? 0.5f * (g[k] + g[k + 1] - slope * ds) : -1.0f;
    const float lb = max_of(b1, b2) - kSlack;
    const bool clear = (dp > reach + clear_by) & (dq > clear_by);
    out[k] = blocked[k] ? std::numeric_limits<float>::infinity() : clear ? lb : -1.0f;
    // Close to the robot the reach time can dip and rise again within a cell.
    const bool near = (dp <= reach + kNear) | (dq <= kNear);
    close[k] = near ? 1.0f : 0.0f;
  }
}

// A ball prototype moved onto one direction: what SBIP's first_in needs.
template <class Proto>
struct LineBall {
  const Proto* p;
  Vec2 o, u;
  Vec2 position(double t) const { return o + u * p->distance(t); }
};

struct Span {
  double a, b;
};

// Whether a chip can be touched in a cell (by robots of one height): nowhere, all along, in parts.
constexpr unsigned char kTouchNone = 0, kTouchAll = 1, kTouchPart = 2;

// What refine needs of a chip at one speed, for one team.
struct ChipCells {
  const std::vector<Span>* low;  // s-windows it can be touched in
  const unsigned char* touch;    // [cell]: kTouch*
  const unsigned char* landing;  // [cell]: it lands in the cell
};

// One direction's line, shared by every ball kicked along it (step 1).
struct Line {
  Vec2 o, u;        // origin, unit direction
  double s_exit;    // m, where it leaves the field
  int kd;           // cells on it
  Span defense[2];  // the defense areas it crosses, in s
  int ndef;
};

// One (kind, speed) on a line: the ball and its tables (step 2).
template <class Proto>
struct Ray {
  LineBall<Proto> ball;
  const Proto* proto;  // the ball along +x
  const float* tb;     // [grid point]: its time at s (float, for the bounds)
  const double* tbd;   // the same, exact
  double s_stop;       // m, where it stops
  int k_end;           // cells up to the stop or the exit
  bool is_chip;
  ChipCells chip[2];   // per team (a chip only)
  const ChipCells* chip_for(int team) const { return is_chip ? &chip[team] : nullptr; }
};

// The first robot of each team (0: ours, 1: theirs) for one ball: its time (or the cut the team
// was searched up to), the robot (-1: none), where it receives.
struct Firsts {
  double t[2] = {kNever, kNever};
  int r[2] = {-1, -1};
  Vec2 p[2];
};

// A part of a cell being refined, in time: the robot is late at its start ta (f(ta) = fa > 0);
// [a, b] brackets the first crossing (f(a) = ya > 0, f(b) = yb); sb is the distance at b.
struct Bracket {
  double s_a, ta, fa, a, ya, b, yb, sb;
};

// A part's outcome other than a time (times are >= 0): late all along; its bracket still open.
constexpr double kLate = -1, kOpen = -2;

// Whether f = reach time - ball time stays positive over a part [sa, sb] of a cell whose ends are
// late (fa, fb > 0), from the reach time's slope bound L over the cell: the reach time is above
// max(ga - L x, gb - L (len - x)), and the ball's time below the chord between its ends (a ball
// only slows down, so its time to cover s is convex). The least difference is at the corner, or
// at the far end where the reach time cannot fall as fast as the ball's time grows.
inline bool late_all_along(double sa, double ta, double fa, double sb, double tb, double fb, double L) {
  const double len = sb - sa;
  if (!(len > 0) || !(L > 0) || fa <= kSlack || fb <= kSlack) return false;
  const double ga = fa + ta, gb = fb + tb, c = (tb - ta) / len;
  const double x = std::clamp((ga - gb + L * len) / (2 * L), 0.0, len);
  const double f_min = std::min(ga - L * x, gb - L * (len - x)) - (ta + c * x);
  return f_min > kSlack;
}

// Regula falsi on a sign change (f(a) > 0 >= f(b)), narrowing [a, b] to kTol; ya and yb stay the
// values of f at the ends. Each round tries the two neighbours of the falsi point, just under
// kTol/2 away: they do not depend on each other, so the processor evaluates them side by side,
// and where the root lies between them (the usual second round) the bracket is done. An end kept
// twice has its weight halved (Illinois) so that a curved f cannot keep one end still.
template <class F>
void falsi(const F& f, double& a, double& ya, double& b, double& yb) {
  double wa = ya, wb = yb;
  int side = 0;
  for (int it = 0; it < 60 && b - a > kTol; ++it) {
    double m = b - wb * (b - a) / (wb - wa);
    const double h = 0.45 * kTol;
    m = std::clamp(m, a + h, b - h);
    const double m0 = m - h, m1 = m + h;
    const double y0 = f(m0), y1 = f(m1);
    if (y0 > 0 && y1 <= 0) {
      a = m0;
      ya = y0;
      b = m1;
      yb = y1;
      return;
    }
    if (y0 > 0) {  // and y1 > 0: the root is past m1
      a = m1;
      ya = wa = y1;
      if (side == 1) wb *= 0.5;
      side = 1;
    } else {  // at or before m0
      b = m0;
      yb = wb = y0;
      if (side == -1) wa *= 0.5;
      side = -1;
    }
  }
}

class CpuBackend final : public Backend {
 public:
  explicit CpuBackend(int threads)
      : pool_(threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))) {}
  std::string name() const override { return "cpu x" + std::to_string(pool_.size()); }

  void search(const PassSearchInput& in, PassSearchResult& out) override {
    const auto t0 = std::chrono::steady_clock::now();
    detail::check_input(in);
    prepare(in);
    const Grid& g = in.grid;
    if (in.want_cells) {
      out.cells.assign(static_cast<std::size_t>(kKinds) * g.directions * g.speeds, Cell{});
    } else {
      out.cells.clear();
    }
    found_.resize(static_cast<std::size_t>(kKinds) * g.directions);
    scratch_.resize(pool_.size());
    const std::function<void(int, int)> job = [&](int d, int w) { direction(in, d, w, out); };
    pool_.run(g.directions, job);
    // Each (kind, direction) holds its passes by speed: in that order they are sorted.
    out.feasible.clear();
    for (auto& f : found_) out.feasible.insert(out.feasible.end(), f.begin(), f.end());
    detail::pick_best(out);
    out.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  // The shot search's rays and the running points' grid points on the pool: the same item
  // functions as the free functions' loops, so the same answers.
  ShotResult shot_search(const ShotInput& in) override {
    detail::make_shot_scene(in, shot_);
    values_.resize(static_cast<std::size_t>(shot_.scene.count));
    on_pool(shot_.scene.count, 4,
            [&](int i) { values_[static_cast<std::size_t>(i)] = shot_run::shot_ray_item(shot_.scene, i); });
    return detail::finish_shot(in, shot_.scene, values_.data());
  }
  std::vector<RunZone> running_points(const RunInput& in) override {
    detail::make_run_scene(in, run_);
    values_.resize(static_cast<std::size_t>(run_.scene.points));
    on_pool(run_.scene.points, 64,
            [&](int i) { values_[static_cast<std::size_t>(i)] = shot_run::run_item(run_.scene, i); });
    return detail::finish_run(run_.scene, values_.data());
  }

 private:
  // f(i) for i in [0, n), in tasks of `chunk` items.
  template <class F>
  void on_pool(int n, int chunk, const F& f) {
    const std::function<void(int, int)> job = [&](int task, int) {
      for (int i = task * chunk, end = std::min(n, i + chunk); i < end; ++i) f(i);
    };
    pool_.run((n + chunk - 1) / chunk, job);
  }

  struct Robot {
    Robot(const model::RobotParams& p, const RobotState& s, double ball_radius)
        : r{p, s.pos, s.vel, s.keeper, false}, reach(p.radius + ball_radius), id(s.id), time(r, reach),
          params_f(p.as<float>()),
          time_f({params_f, {float(s.pos.x), float(s.pos.y)}, {float(s.vel.x), float(s.vel.y)}, s.keeper, false},
                 float(reach)),
          speed0_f(float(r.vel.norm())), kslope_f(float(sd::robot_time_slope_k(p, r.vel.norm()))) {}
    Interceptor r;
    double reach;
    int id;
    sd::RobotTimeT<double> time;   // its exact reach time to a point
    model::RobotParamsF params_f;  // in float, for the tables: its limits,
    sd::RobotTimeT<float> time_f;  // its reach time,
    float speed0_f, kslope_f;      // its speed and robot_time_slope_k
  };
  struct Scratch {
    std::vector<float> g, lb, close, slope;  // [robot][grid point or cell], rows of stride
    int stride = 0;
    std::vector<int> ptr;
    std::vector<double> s_late;  // m: the robot is late before this for the speeds still to come
    std::vector<double> g_late;  // s: its reach time at s_late (a speed-independent point)
    std::vector<float> lbt;
    std::vector<int> cand;   // robots whose bound beats the team's best
    std::vector<unsigned char> blocked;       // cell wholly inside a defense area
    std::vector<unsigned char> unblocked;     // all zero
    std::vector<unsigned char> defense_edge;  // cell partly inside one
  };

  void prepare(const PassSearchInput& in) {
    robots_.clear();
    for (const RobotState& r : in.ours)
      if (r.id != in.passer_id) robots_.emplace_back(in.our_params, r, in.ball.radius);
    n_mates_ = static_cast<int>(robots_.size());  // ours first, then theirs
    for (const RobotState& r : in.theirs) robots_.emplace_back(in.their_params, r, in.ball.radius);
    prepare_balls(in);
  }

  // The balls of every speed along +x from the origin and their tables. They depend on none of
  // the robots' states, so they are kept while what they do depend on stays the same (every
  // frame of a match).
  void prepare_balls(const PassSearchInput& in) {
    const Grid& g = in.grid;
    const model::BallParams& bp = in.ball;
    const std::vector<double> key{bp.radius, bp.acc_slide, bp.acc_roll, bp.k_switch, bp.max_speed, bp.gravity,
                                  bp.chip_damping_xy_first, bp.chip_damping_xy_others, bp.chip_damping_z,
                                  bp.chip_min_hop_height, double(g.speeds), g.speed_min, g.speed_max,
                                  g.chip_elevation, in.field.length, in.field.width, in.field.boundary,
                                  in.our_params.height, in.their_params.height};
    if (key == balls_key_) return;
    balls_key_ = key;
    // The line length is bounded by the field's diagonal.
    const double diag = std::hypot(in.field.length + 2 * in.field.boundary, in.field.width + 2 * in.field.boundary);
    cells_ = static_cast<int>(std::ceil(diag / kCell)) + 1;
    const int S = g.speeds;
    flat_.resize(S);
    chip_.resize(S);
    s_stop_.assign(2 * S, 0.0);
    tb_.assign(static_cast<std::size_t>(2) * S * (cells_ + 1), kNeverF);
    tbd_.assign(tb_.size(), kNever);
    low_[0].assign(S, {});
    low_[1].assign(S, {});
    touch_[0].assign(static_cast<std::size_t>(S) * (cells_ + 1), kTouchNone);
    touch_[1].assign(static_cast<std::size_t>(S) * (cells_ + 1), kTouchNone);
    landing_cells_.assign(static_cast<std::size_t>(S) * (cells_ + 1), 0);
    carry_.assign(2 * S, 0);
    for (int j = 0; j < S; ++j) {
      const double v = g.speed(j);
      flat_[j] = FlatBall::kick(in.ball, {}, v, 0.0);
      chip_[j] = ChipBall::kick(in.ball, {}, v, g.chip_elevation, 0.0);
      s_stop_[j] = flat_[j].s_stop;
      s_stop_[S + j] = chip_[j].s_stop();
      for (int k = 0; k <= cells_; ++k) {
        const double s = k * kCell;
        const std::size_t at_flat = static_cast<std::size_t>(j) * (cells_ + 1) + k;
        const std::size_t at_chip = static_cast<std::size_t>(S + j) * (cells_ + 1) + k;
        tbd_[at_flat] = flat_[j].time_at_distance(s);
        tbd_[at_chip] = chip_[j].time_at_distance(s);
        tb_[at_flat] = static_cast<float>(tbd_[at_flat]);
        tb_[at_chip] = static_cast<float>(tbd_[at_chip]);
      }
      // The sweep's pointers carry over from the slower speed only where this ball is no later
      // at any grid point: always for flat kicks; a chip that gains a hop rolls slower and may
      // stop shorter, so there the sweep starts again.
      for (int kind = 0; kind < 2; ++kind) {
        bool mono = j > 0;
        const float* now = &tb_[static_cast<std::size_t>(kind * S + j) * (cells_ + 1)];
        for (int k = 0; mono && k <= cells_; ++k) mono = now[k] <= now[k - (cells_ + 1)];
        carry_[kind * S + j] = mono;
      }
      // Where a chip lands its speed jumps: f may cross twice in that cell (or the two a landing
      // is the border of).
      const auto mark = [&](double sl) {
        if (!(sl >= 0) || sl > (cells_ + 1) * kCell) return;
        unsigned char* row = &landing_cells_[static_cast<std::size_t>(j) * (cells_ + 1)];
        const int k = static_cast<int>(std::floor(sl / kCell));
        for (int kk = std::max(0, k - 1); kk <= std::min(cells_, k + 1); ++kk)
          if (sl >= kk * kCell && sl <= (kk + 1) * kCell) row[kk] = 1;
      };
      for (int i = 1; i < chip_[j].hops; ++i) mark(chip_[j].hop[i].s0);
      mark(chip_[j].s_roll);
      for (int team = 0; team < 2; ++team) {  // where a chip is low enough to touch, in s
        const double h = team == 0 ? in.our_params.height : in.their_params.height;
        double wa[sd::kMaxIntervals], wb[sd::kMaxIntervals];
        const int n = chip_[j].touch_windows(h, wa, wb, sd::kMaxIntervals);
        for (int i = 0; i < n; ++i)
          low_[team][j].push_back({chip_[j].distance(wa[i]), wb[i] >= kNever ? kNever : chip_[j].distance(wb[i])});
        unsigned char* touch = &touch_[team][static_cast<std::size_t>(j) * (cells_ + 1)];
        for (int k = 0; k <= cells_; ++k) {
          const double c0 = k * kCell, c1 = (k + 1) * kCell;
          unsigned char t = kTouchNone;
          for (const Span& w : low_[team][j]) {
            if (w.a <= c0 && w.b >= c1) t = kTouchAll;
            if (t != kTouchAll && w.a < c1 && w.b > c0) t = kTouchPart;
          }
          touch[k] = t;
        }
      }
    }
  }

  // ---- step 1: the line and the robots' tables along it ----

  Line make_line(const PassSearchInput& in, int d, Scratch& sc) const {
    Line l;
    const double angle = in.grid.direction(d);
    l.o = in.origin;
    l.u = {std::cos(angle), std::sin(angle)};
    l.s_exit = in.field.exit_distance(l.o, l.u, dpps::kLineMax);
    l.kd = std::min(cells_, static_cast<int>(std::ceil(l.s_exit / kCell)));
    l.ndef = 0;
    for (int a = 0; a < 2; ++a) {
      const auto area = a == 0 ? in.field.our_defense_area() : in.field.their_defense_area();
      double s0 = 0, s1 = 0;
      if (area.clip(l.o, l.u, dpps::kLineMax, s0, s1)) l.defense[l.ndef++] = {s0, s1};
    }
    // For non-keepers: cells wholly inside a defense area, and cells it cuts.
    sc.blocked.assign(l.kd + 1, 0);
    sc.defense_edge.assign(l.kd + 1, 0);
    for (int k = 0; k < l.kd; ++k) {
      const double c0 = k * kCell, c1 = std::min((k + 1) * kCell, l.s_exit);
      for (int a = 0; a < l.ndef; ++a) {
        if (l.defense[a].a <= c0 && l.defense[a].b >= c1) {
          sc.blocked[k] = 1;
        } else if (l.defense[a].a < c1 && l.defense[a].b > c0) {
          sc.defense_edge[k] = 1;
        }
      }
    }
    return l;
  }

  // One row per robot: reach time at every grid point, lower bound in every cell.
  void robot_tables(const Line& l, Scratch& sc) const {
    const int n = static_cast<int>(robots_.size());
    sc.stride = (l.kd + 1 + 7) / 8 * 8;
    const std::size_t size = static_cast<std::size_t>(sc.stride) * n;
    for (auto* v : {&sc.g, &sc.lb, &sc.close, &sc.slope}) v->resize(size);
    sc.unblocked.assign(l.kd + 1, 0);  // for the keeper
    const float ox = static_cast<float>(l.o.x), oy = static_cast<float>(l.o.y);
    const float ux = static_cast<float>(l.u.x), uy = static_cast<float>(l.u.y);
    for (int i = 0; i < n; ++i) {
      const Robot& R = robots_[i];
      const sd::RobotTimeT<float>& tf = R.time_f;
      const Vec2 p{tf.pos.x, tf.pos.y}, q = p + Vec2{tf.vel.x, tf.vel.y} * tf.reaction_time;
      const std::size_t row = static_cast<std::size_t>(i) * sc.stride;
      if (R.speed0_f > R.params_f.max_speed) {
        robot_time_line<false>(tf, ox, oy, ux, uy, l.kd + 1, &sc.g[row]);
      } else {
        robot_time_line<true>(tf, ox, oy, ux, uy, l.kd + 1, &sc.g[row]);
      }
      lower_bound_line(R.params_f, tf.reach, R.speed0_f, R.kslope_f, static_cast<float>((q - l.o).dot(l.u)),
                       static_cast<float>(std::fabs(l.u.cross(q - l.o))), static_cast<float>((p - l.o).dot(l.u)),
                       static_cast<float>(std::fabs(l.u.cross(p - l.o))), l.kd, &sc.g[row],
                       R.r.keeper ? sc.unblocked.data() : sc.blocked.data(), &sc.lb[row], &sc.close[row],
                       &sc.slope[row]);
    }
  }

  // ---- step 2: one ball on the line ----

  template <class Proto>
  Ray<Proto> make_ray(const Line& l, int kind, int j, const Proto& proto) const {
    const int S = static_cast<int>(flat_.size());
    const std::size_t at = static_cast<std::size_t>(kind * S + j) * (cells_ + 1);
    Ray<Proto> r{{&proto, l.o, l.u}, &proto, &tb_[at], &tbd_[at], s_stop_[kind * S + j], 0, kind == 1, {}};
    r.k_end = std::min(l.kd, static_cast<int>(std::ceil(std::min(r.s_stop, l.s_exit) / kCell)));
    if (r.is_chip) {
      const std::size_t at_j = static_cast<std::size_t>(j) * (cells_ + 1);
      for (int team = 0; team < 2; ++team)
        r.chip[team] = {&low_[team][j], &touch_[team][at_j], &landing_cells_[at_j]};
    }
    return r;
  }

  // ---- step 3: the sweep ----

  // Moves robot r's pointer past the cells its lower bound proves late for this ball; returns the
  // ball's time at the pointer (a lower bound of the interception), or never.
  float sweep(Scratch& sc, int r, const float* tb, int k_end) const {
    int p = sc.ptr[r];
    const float* lb = &sc.lb[static_cast<std::size_t>(r) * sc.stride];
    while (p < k_end && lb[p] > tb[p + 1]) ++p;
    sc.ptr[r] = p;
    return p < k_end ? tb[p] : kNeverF;
  }

  // Without cells, before any refinement: the least of the teammates' bounds (swept until one is
  // not never; the other pointers bound too, if less tightly). Never: no teammate can intercept.
  float pre_sweep(Scratch& sc, const float* tb, int k_end) const {
    float floor = kNeverF;
    for (int r = 0; r < n_mates_; ++r) {
      if (sc.ptr[r] >= k_end) continue;
      floor = std::min(floor, floor < kNeverF ? tb[sc.ptr[r]] : sweep(sc, r, tb, k_end));
    }
    return floor;
  }

  // ---- steps 4 and 6: the first robot of each team ----

  // The first teammate and opponent for one ball. With cells both are resolved exactly (the
  // teammates first). Without (step 6): no teammate can intercept, no pass and no opponent to
  // resolve; after a speed without a pass the opponents go first: a teammate must then beat them
  // by the threshold, which cuts its search short. Opponents are resolved only up to the
  // teammate's time plus the horizon (later ones change neither the verdict nor the score: the
  // candidate says none), and only until one comes no later than the teammates' lower bound plus
  // the threshold (the pass is lost: the opponents' cut).
  template <class Proto>
  Firsts firsts(const PassSearchInput& in, const Line& line, const Ray<Proto>& ray, const int* last_win,
                bool last_lost, Scratch& sc) const {
    Firsts f;
    const bool lean = !in.want_cells;
    float mate_floor = kNeverF;  // the first teammate's time is no earlier
    if (lean) {
      mate_floor = pre_sweep(sc, ray.tb, ray.k_end);
      if (mate_floor >= kNeverF) return f;
    }
    const int first = lean && last_lost ? 1 : 0;
    for (int pass = 0; pass < 2; ++pass) {
      const int team = pass == 0 ? first : 1 - first;
      double lost_at = -1;  // an opponent this early loses the pass (lean only)
      if (lean && team == 1) {
        if (pass == 0) {
          lost_at = double(mate_floor) - kSlack + in.margin_threshold;
        } else {
          if (f.r[0] < 0) break;
          f.t[1] = f.t[0] + detail::opp_horizon(in);
          lost_at = f.t[0] + in.margin_threshold;
        }
      } else if (lean && pass == 1 && f.r[1] >= 0) {
        f.t[0] = f.t[1] - in.margin_threshold;
      }
      team_sweep(in, line, ray, team, last_win[team], lost_at, sc, f);
      if (f.t[team] <= lost_at) break;
    }
    return f;
  }

  // One team's first robot, searched only before f.t[team] (the best so far, or a cut): the slower
  // ball's winner first (usually the winner again: its time cuts the others short), then the
  // others swept and refined in the order of their bounds. Stops once the team's best is no
  // later than lost_at (without cells: the pass is lost).
  template <class Proto>
  void team_sweep(const PassSearchInput& in, const Line& line, const Ray<Proto>& ray, int team, int lw,
                  double lost_at, Scratch& sc, Firsts& f) const {
    const auto try_robot = [&](int r) {
      // An opponent surely early enough to lose the pass needs no refining.
      if (lost_at >= 0) {
        const ChipCells* cc = ray.chip_for(team);
        const double early =
            early_at(sc, r, ray.tbd, ray.k_end, cc ? cc->touch : nullptr, std::min(lost_at, in.t_max));
        if (early <= lost_at) {
          f.t[team] = early;
          f.r[team] = r;
          return;
        }
      }
      Vec2 at;
      const double t = refine(in, line, ray, ray.chip_for(team), r, sc, f.t[team], at);
      if (t < f.t[team]) {
        f.t[team] = t;
        f.r[team] = r;
        f.p[team] = at;
      }
    };
    if (lw >= 0 && sweep(sc, lw, ray.tb, ray.k_end) < f.t[team]) try_robot(lw);
    if (f.t[team] <= lost_at) return;
    // The ball's time at a robot's pointer bounds its interception from below, so a robot whose
    // bound at its pointer cannot beat the best is left as it is (its pointer waits, valid for
    // faster balls); the rest are swept first.
    int cand = 0;
    for (int r = team == 0 ? 0 : n_mates_, r_end = team == 0 ? n_mates_ : static_cast<int>(robots_.size());
         r < r_end; ++r) {
      if (r == lw || sc.ptr[r] >= ray.k_end || ray.tb[sc.ptr[r]] >= f.t[team]) continue;
      const float lbt = sweep(sc, r, ray.tb, ray.k_end);
      if (lbt < f.t[team]) {
        sc.lbt[r] = lbt;
        sc.cand[cand++] = r;
      }
    }
    // Then in the order of their bounds, each cutting the rest short.
    while (cand > 0) {
      int at = 0;
      for (int q = 1; q < cand; ++q)
        if (sc.lbt[sc.cand[q]] < sc.lbt[sc.cand[at]]) at = q;
      const int r = sc.cand[at];
      sc.cand[at] = sc.cand[--cand];
      if (sc.lbt[r] < f.t[team]) try_robot(r);
      if (f.t[team] <= lost_at) return;
    }
  }

  // The ball's time at the first grid point from robot r's pointer on, up to the ball's time
  // `until`, where the robot is early (from the table, by more than its rounding) and may touch
  // the ball (outside and off the edge of the defense areas unless a keeper; under a chip
  // touchable all over the cell): the robot's interception is no later. Never if there is none.
  double early_at(const Scratch& sc, int r, const double* tbd, int k_end, const unsigned char* touch,
                  double until) const {
    const std::size_t row = static_cast<std::size_t>(r) * sc.stride;
    const bool keeper = robots_[r].r.keeper;
    const auto clear = [&](int k) { return keeper || k < 0 || (!sc.blocked[k] && !sc.defense_edge[k]); };
    for (int k = sc.ptr[r]; k < k_end && tbd[k] <= until; ++k) {
      if (double(sc.g[row + k]) + kSlack > tbd[k]) continue;
      if (clear(k) && clear(k - 1) && (!touch || touch[k] == kTouchAll)) return tbd[k];
    }
    return kNever;
  }

  static void set_late(Scratch& sc, int ri, double s, double g) {
    sc.s_late[ri] = s;
    sc.g_late[ri] = g;
  }

  // ---- step 4: refinement inside the candidate cells ----

  // The exact first interception of robot ri inside the cells from its pointer on, before cutoff,
  // or never. Cells proven late from the pointer on stay late for every faster ball (it is earlier
  // everywhere): the pointer moves past them. For a chip only cells it could be touched in all
  // along (a faster chip is high there, or low and earlier).
  template <class Proto>
  double refine(const PassSearchInput& in, const Line& line, const Ray<Proto>& ray, const ChipCells* chip, int ri,
                Scratch& sc, double cutoff, Vec2& at) const {
    bool advance = true;
    const std::size_t row = static_cast<std::size_t>(ri) * sc.stride;
    const float* lbr = &sc.lb[row];
    for (int k = sc.ptr[ri]; k < ray.k_end; ++k) {
      if (advance) sc.ptr[ri] = k;
      const float lb = lbr[k];
      if (lb > ray.tb[k + 1]) continue;
      bool near = lb < 0 || sc.close[row + k] > 0;
      if (chip) near = near || chip->landing[k];
      if (ray.tb[k] >= cutoff) return kNever;
      if ((k + 1) * kCell > ray.s_stop) advance = false;
      // A chip high all over the cell: nothing to search, and nothing proven for faster chips.
      const unsigned char touch = chip ? chip->touch[k] : kTouchAll;
      if (touch == kTouchNone) {
        advance = false;
        continue;
      }
      Span parts[8];
      const int n = allowed_parts(line, chip, touch, robots_[ri].r.keeper, k, sc, parts, advance);
      for (int q = 0; q < n; ++q) {
        const double t = refine_part(in, ray, ri, k, parts[q], near, lb >= 0, cutoff, sc, advance, at);
        if (t != kLate) return t;
      }
    }
    return kNever;
  }

  // Cell k's allowed parts, in s: before the exit, out of the defense areas (non-keepers), where a
  // chip is low (clears advance where the chip is high somewhere in the cell).
  static int allowed_parts(const Line& line, const ChipCells* chip, unsigned char touch, bool keeper, int k,
                           const Scratch& sc, Span* parts, bool& advance) {
    int n = 0;
    parts[n++] = {k * kCell, std::min((k + 1) * kCell, line.s_exit)};
    if (!keeper && sc.defense_edge[k]) {
      for (int i = 0; i < line.ndef; ++i) {
        const Span& def = line.defense[i];
        Span next[8];
        int m = 0;
        for (int q = 0; q < n; ++q) {
          if (def.b <= parts[q].a || def.a >= parts[q].b) {
            next[m++] = parts[q];
          } else {
            if (def.a > parts[q].a && m < 8) next[m++] = {parts[q].a, def.a};
            if (def.b < parts[q].b && m < 8) next[m++] = {def.b, parts[q].b};
          }
        }
        std::copy(next, next + m, parts);
        n = m;
      }
    }
    if (touch == kTouchPart) {
      Span next[8];
      int m = 0;
      double cut = 0;
      for (int q = 0; q < n; ++q) {
        cut += parts[q].b - parts[q].a;
        for (const Span& w : *chip->low) {
          const double a = std::max(parts[q].a, w.a), b = std::min(parts[q].b, w.b);
          if (a < b && m < 8) {
            next[m++] = {a, b};
            cut -= b - a;
          }
        }
      }
      if (cut > 1e-12) advance = false;
      std::copy(next, next + m, parts);
      n = m;
    }
    return n;
  }

  // One allowed part of cell k: its refinement bracket, then where needed the chord test and the
  // branch and bound, then regula falsi. Returns the interception time (with `at`), never (nothing
  // before the cutoff or the horizon) or kLate (the part is late all along: the next one).
  template <class Proto>
  double refine_part(const PassSearchInput& in, const Ray<Proto>& ray, int ri, int k, Span part, bool near,
                     bool has_bound, double cutoff, Scratch& sc, bool& advance, Vec2& at) const {
    const Robot& R = robots_[ri];
    const auto f = [&](double t) { return R.time(ray.ball.position(t)) - t; };
    Bracket br;
    double t = bracket(in, ray, ri, k, part, near, cutoff, sc, advance, br, at);
    if (t == kOpen && (near || br.yb > 0)) {
      const double slope = sc.slope[static_cast<std::size_t>(ri) * sc.stride + k];
      t = branch_and_bound(in, ray, ri, f, has_bound, slope, sc, advance, br, at);
    }
    if (t != kOpen) return t;
    // Smooth, with a sign change: regula falsi.
    falsi(f, br.a, br.ya, br.b, br.yb);
    if (advance) set_late(sc, ri, ray.proto->distance(br.a), br.ya + br.a);
    at = ray.ball.position(br.b);
    return br.b;
  }

  // Where f may dip and rise again (next to the robot, over a chip's landing) or the far end is
  // late: first the chord test (both ends late, the slope bound valid), then SBIP's branch and
  // bound (first_in, leaf kCoarseEps: it cannot skip a longer window; the reference's steps are 67
  // times coarser). Next to the robot with a crossing in the bracket, regula falsi finds it first
  // and the search looks only before it for an earlier window. Returns kLate, a time, or kOpen with
  // the bracket narrowed to kCoarseEps around the first crossing, for regula falsi to polish.
  template <class Proto, class F>
  double branch_and_bound(const PassSearchInput& in, const Ray<Proto>& ray, int ri, const F& f, bool has_bound,
                          double slope, Scratch& sc, bool& advance, Bracket& br, Vec2& at) const {
    const Robot& R = robots_[ri];
    double hi = br.b, ca = br.a, cya = br.ya, c = br.b;
    if (br.yb <= 0) {
      double cyb = br.yb;
      falsi(f, ca, cya, c, cyb);
      hi = std::max(br.ta, c - kCoarseEps);
    } else if (has_bound && br.b < in.t_max && br.sb < ray.s_stop &&
               late_all_along(br.s_a, br.ta, br.fa, br.sb, br.b, br.yb, slope)) {
      return kLate;
    }
    const auto res = sd::first_in(ray.ball, R.r, R.reach, br.ta, hi, kCoarseEps);
    if (!res.found) {
      if (br.yb > 0) return kLate;
      if (advance) set_late(sc, ri, ray.proto->distance(ca), cya + ca);
      at = ray.ball.position(c);
      return c;
    }
    // The first crossing lies within kCoarseEps before what it found (its leaf started late).
    br.b = res.t;
    br.yb = f(br.b);
    br.a = std::max(br.ta, br.b - kCoarseEps);
    br.ya = br.a == br.ta ? br.fa : f(br.a);
    if (br.ya <= 0) {
      at = ray.ball.position(br.a);
      return br.a;
    }
    return kOpen;
  }

  // The refinement bracket of a part: from the robot's last crossing at a slower speed on (it was
  // late before it for the slower ball, so for this one too; its reach time there is kept), up to
  // the part's end, where the ball enters the robot's reach circle (a sure interception) or the
  // cutoff (nothing after it can beat the team's best: the pointer then stays, the rest of the
  // cell unproven). Ends on the grid take f from the tables (float, within kSlack), others exactly.
  template <class Proto>
  double bracket(const PassSearchInput& in, const Ray<Proto>& ray, int ri, int k, Span part, bool near,
                 double cutoff, Scratch& sc, bool& advance, Bracket& br, Vec2& at) const {
    const Robot& R = robots_[ri];
    const Proto& proto = *ray.proto;
    const auto f = [&](double t) { return R.time(ray.ball.position(t)) - t; };
    const double s_a = std::max(part.a, sc.s_late[ri]);
    if (s_a >= part.b) return kLate;
    const bool a_grid = s_a == k * kCell, b_grid = part.b == (k + 1) * kCell;
    const double ta = a_grid ? ray.tbd[k] : proto.time_at_distance(s_a);
    if (ta > in.t_max || ta >= cutoff) return kNever;
    const double t_end =
        part.b >= ray.s_stop ? in.t_max : std::min(b_grid ? ray.tbd[k + 1] : proto.time_at_distance(part.b), in.t_max);
    if (t_end >= in.t_max) advance = false;  // late up to the horizon is not late for good
    const float* gk = &sc.g[static_cast<std::size_t>(ri) * sc.stride + k];
    const double fa = a_grid ? double(gk[0]) - ta : s_a == sc.s_late[ri] ? sc.g_late[ri] - ta : f(ta);
    if (fa <= 0) {
      at = ray.ball.position(ta);
      return ta;
    }
    double b = t_end;
    const Vec2 rel = R.r.pos - ray.ball.o;
    const double r_in = R.reach * (1 - 1e-9);  // just inside, so that rounding keeps it early
    const double h = ray.ball.u.cross(rel), half2 = r_in * r_in - h * h;
    bool b_moved = false;
    if (near && half2 > 0) {
      const double s_in = ray.ball.u.dot(rel) - std::sqrt(half2);
      if (s_in > part.a && s_in < part.b) {
        b = proto.time_at_distance(s_in);
        b_moved = true;
      }
    }
    const bool capped = b > cutoff;
    if (capped) {
      b = cutoff;
      advance = false;
    }
    const double sb = capped || b_moved ? proto.distance(b) : part.b;
    const double yb = b_grid && !b_moved && !capped && t_end < in.t_max ? double(gk[1]) - b : f(b);
    br = {s_a, ta, fa, ta, fa, b, yb, sb};
    return kOpen;
  }

  // ---- one direction (a task for the pool): steps 1 to 5 ----

  static void restart(Scratch& sc) {
    std::fill(sc.ptr.begin(), sc.ptr.end(), 0);
    std::fill(sc.s_late.begin(), sc.s_late.end(), 0.0);
  }

  void direction(const PassSearchInput& in, int d, int w, PassSearchResult& out) {
    const Grid& g = in.grid;
    Scratch& sc = scratch_[w];
    const Line line = make_line(in, d, sc);
    robot_tables(line, sc);
    const std::size_t n = robots_.size();
    sc.ptr.resize(n);
    sc.s_late.resize(n);
    sc.g_late.resize(n);
    sc.lbt.resize(n);
    sc.cand.resize(n);
    for (int kind = 0; kind < kKinds; ++kind) {
      std::vector<Candidate>& found = found_[static_cast<std::size_t>(kind) * g.directions + d];
      found.clear();
      if ((kind == 0 && !g.flat) || (kind == 1 && !g.chip)) continue;
      restart(sc);
      int last_win[2] = {-1, -1};
      bool last_lost = false;  // the slower ball had no pass
      // Speeds in increasing order: the pointers carry over unless this ball is later somewhere.
      for (int j = 0; j < g.speeds; ++j) {
        if (!carry_[kind * g.speeds + j]) restart(sc);
        const Firsts f = kind == 0 ? firsts(in, line, make_ray(line, 0, j, flat_[j]), last_win, last_lost, sc)
                                   : firsts(in, line, make_ray(line, 1, j, chip_[j]), last_win, last_lost, sc);
        last_win[0] = f.r[0];
        last_win[1] = f.r[1];
        // Step 5: the verdict; a feasible cell's candidate, collected in order.
        Candidate c;
        Cell scratch_cell;
        const Kind kk = static_cast<Kind>(kind);
        const int mate_id = f.r[0] >= 0 ? robots_[f.r[0]].id : -1;
        const double opp_t = f.r[1] >= 0 ? f.t[1] : kNever;  // (f.t[1] may be a cut)
        last_lost = !detail::finish_cell(in, kk, d, j, mate_id, f.t[0], f.p[0], opp_t,
                                         in.want_cells ? out.cells[out.cell_index(kk, d, j, g)] : scratch_cell, c);
        if (!last_lost) found.push_back(c);
      }
    }
  }

  detail::Pool pool_;
  std::vector<Robot> robots_;
  int n_mates_ = 0;
  int cells_ = 0;
  std::vector<FlatBall> flat_;
  std::vector<ChipBall> chip_;
  std::vector<double> s_stop_;
  std::vector<float> tb_;               // [kind][speed][grid point]: ball time at s
  std::vector<double> tbd_;             // the same, exact
  std::vector<std::vector<Span>> low_[2];  // [team][speed]: s-windows a chip can be touched in
  std::vector<unsigned char> touch_[2];    // [team][speed][cell]: kTouch*
  std::vector<unsigned char> landing_cells_;  // [speed][cell]: a chip lands in the cell
  std::vector<char> carry_;  // [kind][speed]: pointers may carry over from the slower speed
  std::vector<double> balls_key_;  // what the balls' tables were made for
  std::vector<std::vector<Candidate>> found_;  // [kind][direction]: feasible passes by speed
  std::vector<Scratch> scratch_;
  detail::HostShot shot_;       // the shot search's scene
  detail::HostRun run_;         // the running points' scene
  std::vector<double> values_;  // a margin per ray or a score per grid point
};

}  // namespace

std::unique_ptr<Backend> make_cpu_backend(int threads) { return std::make_unique<CpuBackend>(threads); }

}  // namespace tiki::gpu_search
