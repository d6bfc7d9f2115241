// Path planning among the robots (obstacles.hpp), besides path.hpp's ball circle, defense areas
// and field boundary: sampled bang-bang paths through one intermediate point. Each candidate is
// rolled out with Motion's own law (accelerate, cruise, brake onto the rest of the way, the
// robot's limits) towards the point and then, once past it, path.hpp's way to the target, and
// checked against every robot's predicted position each plan step. The direct way is taken when
// clear; else the clear candidate that arrives first (the last frame's point gets a head start,
// so that the choice does not flicker); when none is clear, the one that hits latest.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "tiki/model/vec2.hpp"
#include "tiki/skills/obstacles.hpp"
#include "tiki/skills/path.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

struct PlanRequest {
  std::uint8_t id = 0;  // ours: itself is no obstacle
  model::Vec2 pos, vel, target;
  double vmax = 0;  // m/s
  bool robots = true;  // plan round the robots (false: path.hpp's way only)
  Keepout keepout;
};

struct PlanResult {
  model::Vec2 way;            // where to head for now
  bool clear = true;          // no robot hit within the horizon
  double first_hit = 0;       // s: when the chosen way hits a robot (clear: the horizon)
  int candidates = 0;         // rolled out this frame
};

// The speed heading from p for `way` on the way to target (Motion's law, which the planner rolls
// out): fast enough to be there soon, slow enough to brake in time over the rest of the way and
// to turn at `way` (path.hpp's turn_speed).
double approach_speed(model::Vec2 p, model::Vec2 way, model::Vec2 target, const Keepout& k, double vmax,
                      const Settings& s);

class Planner {
 public:
  explicit Planner(const Settings& s) : s_(s) {}
  // Plans and writes the chosen way's rollout into `out` (stamped with obs.now()).
  PlanResult plan(const PlanRequest& r, const Obstacles& obs, PlannedPath& out);
  void reset(std::uint8_t id) { via_[id % model::kMaxRobotsPerTeam].reset(); }

 private:
  struct Rollout {
    double hit = 1e9;     // s of the first contact with a robot's keep-off
    double arrive = 1e9;  // s to the target (past the horizon: estimated)
    bool legal = true;    // stays out of the areas, the ball's circle and off the boundary
    model::Vec2 hit_at;   // the robot hit, where it is then
    model::Vec2 hit_from; // ours then
  };
  // A rollout stops early once it cannot beat `beat` (hit sooner, or arrive later while clear).
  Rollout roll(const PlanRequest& r, const std::optional<model::Vec2>& via, PlannedPath* record,
               const Rollout* beat) const;
  // The robots that could come near this frame, where they are at each plan step (made once per
  // plan, shared by all candidates).
  void predict(const PlanRequest& r, const Obstacles& obs);

  struct Near {
    model::Vec2 vel;
    double keep_now;  // m: how close it is now (our keep-off never asks more than that)
    std::array<model::Vec2, PlannedPath::kMaxSteps> at;
  };
  const Settings& s_;
  int steps_ = 0;
  double now_ = 0;
  int near_n_ = 0;
  std::array<Near, 2 * model::kMaxRobotsPerTeam> near_{};
  std::array<std::optional<model::Vec2>, model::kMaxRobotsPerTeam> via_{};
};

}  // namespace tiki::skills
