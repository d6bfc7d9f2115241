// The robots a robot keeps off on its way, where they will be: theirs at constant velocity (the
// world state's), ours along the path their planner chose this frame or the last (at constant
// velocity when they have none, e.g. stopped or just seen).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::skills {

// Where a robot's plan takes it: positions every `step` seconds from `t0` (host time).
struct PlannedPath {
  static constexpr int kMaxSteps = 64;
  static constexpr double kFresh = 0.1;  // s: an older plan is not followed any more
  double t0 = -1;  // host time of the plan; < 0: none
  double step = 0.05;
  int n = 0;
  std::array<model::Vec2, kMaxSteps> pos{};
  // Position at host time t (the last one past its end: the plan ends at rest).
  model::Vec2 at(double t) const;
};

struct Mover {
  model::Vec2 pos, vel;  // m, m/s, at the world state's time
  bool ours = false;
  std::uint8_t id = 0;
  const PlannedPath* path = nullptr;  // ours: their planner's (used while fresh)
  // Where it is `t` seconds after the world state (`now` its host time).
  model::Vec2 at(double t, double now) const {
    return planned(now) ? path->at(now + t) : pos + vel * t;
  }
  bool planned(double now) const {
    return path != nullptr && path->n > 0 && path->t0 >= 0 && now - path->t0 < PlannedPath::kFresh;
  }
};

class Obstacles {
 public:
  // Every robot in the state; ours with their paths from `paths` (by id), which their planners
  // may renew during the frame.
  void see(const tiki_msg_WorldState& world, double now,
           const std::array<PlannedPath, model::kMaxRobotsPerTeam>& paths);
  void clear() { all_.clear(); }
  void add(const Mover& m) { all_.push_back(m); }
  const std::vector<Mover>& all() const { return all_; }
  double now() const { return now_; }

 private:
  std::vector<Mover> all_;
  double now_ = 0;
};

}  // namespace tiki::skills
