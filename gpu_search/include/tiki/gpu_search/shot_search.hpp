// Shot search: from a shooter's position and a kick speed, rays across their goal mouth; along each,
// whether any opponent (keeper included) takes the ball before it crosses the goal line (model/'s
// SBIP). Gives the best target, its margin, and the open angle (the widest run of safe rays), for the
// shooting decision (the pass score's shot-angle feature is the geometric open angle: see README).
#pragma once

#include <vector>

#include "tiki/gpu_search/pass_search.hpp"
#include "tiki/model/rules.hpp"

namespace tiki::gpu_search {

// m/s: the shot tiki judges, a little below the hardest kick tiki-skills gives (the rules' limit
// less its kick_speed_margin): tiki-passsearch's shot/map and the decider's own search.
inline constexpr double kShotKickSpeed = model::rules::kMaxBallSpeed - 1.0;

struct ShotInput {
  Vec2 origin;                     // m, the ball at the shooter
  double kick_speed = 6.0;         // m/s, a flat kick
  std::vector<RobotState> theirs;  // opponents; the keeper flagged
  model::BallParams ball;
  model::RobotParams their_params;
  model::Field field;
  int rays = 32;                   // across the goal mouth, post to post
  // The rays searched: ray_first .. ray_first + ray_count - 1 of them (a shard's contiguous block;
  // ray_count -1: to the last ray). The result then speaks of those rays only.
  int ray_first = 0;
  int ray_count = -1;
  double margin_threshold = 0.0;   // s: a ray is safe when the ball is at the line this much earlier
};

struct ShotResult {
  bool found = false;              // some ray is safe
  Vec2 target;                     // m, on their goal line: the middle of the widest safe run
  double margin = 0;               // s, first opponent minus ball at the goal line, on that ray
  double open_angle = 0;           // rad, as seen from the origin, of the widest safe run
  // The ray the opponents reach latest, safe or not (where a shot that must go goes), and its
  // margin; -1e9 when every ball stops short.
  Vec2 latest_target;
  double latest_margin = -1e9;
  std::vector<double> ray_margin;  // s per searched ray, from ray_first on (-1e9: the ball stops
                                   // short; 1e9: nobody gets there)
};

// Throws std::invalid_argument on input no world state can hold (as Backend::search).
ShotResult shot_search(const ShotInput& in);

// The result from rays searched elsewhere (the shards of shot/map, put together): ray_margin holds
// every ray's margin across the mouth; in gives the origin, the field and the threshold (its
// opponents and ray count are not used).
ShotResult shot_from_rays(const ShotInput& in, const std::vector<double>& ray_margin);

}  // namespace tiki::gpu_search
