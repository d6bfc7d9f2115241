// DPPS, the paper's dynamic passing-point search: for every (kind, direction, speed) of a kick from
// the passer, which robot gets the ball first, whether a teammate wins by more than a margin, and
// the value of every feasible pass; the best flat and the best chip pass.
//
// One function, several backends that compute it (DESIGN.md §7): the serial reference (fixed
// 1/60 s time steps, for tests and benchmarks), the CPU backend (exact, multithreaded), the CUDA
// backend. make_backend() picks one at run time and logs which and why; the backend runs the shot
// search and the running points too (on the host unless it is the CUDA backend).
#pragma once

#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "tiki/model/ball.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/hd.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::gpu_search {

using model::Vec2;

struct RobotState {
  int id = 0;
  Vec2 pos;           // m
  Vec2 vel;           // m/s
  bool keeper = false;  // may receive inside the defense areas
};

enum class Kind : std::uint8_t { flat = 0, chip = 1 };
inline constexpr int kKinds = 2;

struct Grid {
  int directions = 128;                          // over [dir_from, dir_from + dir_span)
  double dir_from = 0.0;                         // rad
  double dir_span = 2.0 * std::numbers::pi;      // rad
  int speeds = 64;                               // from speed_min to speed_max, both included
  double speed_min = 1.0;                        // m/s
  double speed_max = model::BallParams{}.max_speed;  // m/s, the rule's limit
  bool flat = true;                              // search flat kicks
  bool chip = true;                              // search chip kicks
  double chip_elevation = model::RobotParams{}.chip_elevation;  // rad above the ground

  double direction(int d) const { return dir_from + dir_span * d / directions; }
  double speed(int s) const {
    return speeds > 1 ? speed_min + (speed_max - speed_min) * s / (speeds - 1) : speed_min;
  }
};

// Score = margin * w_margin + shot_angle * w_shot_angle - time * w_time
//         - goal_distance * w_goal_distance - refraction * w_refraction (higher is better).
struct Weights {
  double time = 1.0;           // per s of teammate interception time
  // per (open angle / pi): 8, 0.1 rad more of their goal open weighs as much as 0.25 s of ball
  // travel; at 1 the open angle hardly counted, and the receivers tiki chose seldom had a shot
  double shot_angle = 8.0;
  // per (distance to their goal centre / field diagonal): 6, a metre nearer their goal weighs as
  // much as 0.4 s of ball travel; at 2 (0.13 s) short safe passes, backwards as often as not,
  // outscored those that gain ground in matches
  double goal_distance = 6.0;
  double refraction = 0.5;     // per (refraction angle / pi)
  double margin = 1.0;         // per s of margin (capped at margin_cap)
};

struct PassSearchInput {
  Vec2 origin;                   // m, where the ball is kicked from
  int passer_id = -1;            // our robot that kicks (never a receiver)
  std::vector<RobotState> ours;  // up to 16 (model::kMaxRobotsPerTeam)
  std::vector<RobotState> theirs;
  model::BallParams ball;
  model::RobotParams our_params;
  model::RobotParams their_params;
  model::Field field;
  Grid grid;
  double margin_threshold = 0.1;  // s: a teammate must be first by more than this
  double margin_cap = 2.0;        // s: the margin feature saturates here (no opponent at all)
  double t_max = 10.0;            // s: horizon of every interception
  Weights weights;
  bool want_cells = true;  // fill PassSearchResult::cells with every verdict; off, the CUDA backend
                           // copies back only the feasible candidates and the bests, and the CPU
                           // backend resolves only what they need (see Candidate::opp_t)
};

// One (kind, direction, speed) of the grid.
struct Cell {
  std::int16_t mate_id = -1;     // first teammate, -1: none
  bool feasible = false;         // the teammate is first by more than margin_threshold
  float mate_t = model::never<float>();  // s after the kick
  float point_x = 0, point_y = 0;  // m, where the teammate receives
  float opp_t = model::never<float>();   // s, first opponent (never, 1e9: none)
  float margin = 0;              // s, opp_t - mate_t (0 without a teammate)
};

// The five features as they enter the score: times in s, lengths and angles normalised.
struct Features {
  double time = 0;           // s, teammate interception time
  double shot_angle = 0;     // largest open angle at the receiving point into their goal / pi
  double goal_distance = 0;  // distance receiving point to their goal centre / field diagonal
  double refraction = 0;     // angle at the receiver between the incoming ball's line (back to
                             // the passer) and the shot to the goal / pi: 0 straight back, 1 from behind
  double margin = 0;         // s, first opponent minus first teammate, capped at margin_cap
};

struct Candidate {
  Kind kind = Kind::flat;
  int dir = 0, speed = 0;     // grid indices
  double angle = 0;           // rad
  double kick_speed = 0;      // m/s
  int mate_id = -1;
  double t = 0;               // s
  Vec2 point;                 // m
  // s, first opponent (never, 1e9: none; without cells also for one later than
  // t + max(margin_cap, margin_threshold): the search need not look that far, it changes neither
  // the verdict nor the score)
  double opp_t = model::never<double>();
  Features features;
  double score = 0;
};

struct PassSearchResult {
  std::vector<Cell> cells;            // index cell_index(): [kind][direction][speed]; may be
                                      // empty when the input's want_cells is false
  std::vector<Candidate> feasible;    // ordered by kind, direction, speed
  std::optional<Candidate> best_flat;
  std::optional<Candidate> best_chip;
  double elapsed_ms = 0;              // wall time of the search
  std::size_t cell_index(Kind k, int d, int s, const Grid& g) const {
    return (static_cast<std::size_t>(k) * g.directions + d) * g.speeds + s;
  }
};

// The shot search and the running points (shot_search.hpp, running_points.hpp; declared there so
// that this header stays the pass search's).
struct ShotInput;
struct ShotResult;
struct RunInput;
struct RunZone;

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;
  // Fills out (reusing its storage); safe to call repeatedly, not from two threads at once.
  // Throws std::invalid_argument, naming it, on input no world state can hold (a non-finite
  // position, more than 16 robots a team, an empty grid, ...).
  virtual void search(const PassSearchInput& in, PassSearchResult& out) = 0;
  // The same as the free functions shot_search() and running_points(), which these run unless the
  // backend has its own (the CUDA backend's kernels); same threading rule as search().
  virtual ShotResult shot_search(const ShotInput& in);
  virtual std::vector<RunZone> running_points(const RunInput& in);
};

// The serial reference: one thread; for every (kind, direction, speed, robot) time advances in
// fixed steps of step_s until the robot is early (slow: seconds), or with step_s = 0 model/'s SBIP
// gives the exact first interception (a plain scalar oracle). Tests and benchmarks only.
std::unique_ptr<Backend> make_reference_backend(double step_s = 1.0 / 60.0);

// The exact CPU backend (DESIGN.md §7): threads = 0 uses every core; the pool is made once here.
std::unique_ptr<Backend> make_cpu_backend(int threads = 0);

enum class Preference { automatic, cpu, cuda };
// The backend to run: CUDA when built in and a GPU is present (unless cpu is asked for), else the
// CPU backend; logs one line saying which and why.
std::unique_ptr<Backend> make_backend(Preference pref = Preference::automatic, int threads = 0);

// The scoring used by every backend (the same function, so backends agree to float tolerance).
Features features_at(const PassSearchInput& in, Vec2 point, Vec2 ball_dir, double t, double opp_t);
double score_of(const Weights& w, const Features& f);

// The largest angle (rad) at p into their goal mouth not shadowed by the circles (radius r)
// around the opponents.
double open_goal_angle(const model::Field& field, Vec2 p, const std::vector<RobotState>& theirs,
                       double r);

}  // namespace tiki::gpu_search
