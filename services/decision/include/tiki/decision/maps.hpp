// The decider's view of the search server's other two maps: shot/map (rays across their goal
// mouth, sharded by rays) and run/map (the four zones' grids, sharded by zones). Each merger keeps
// the newest frame's shards, complete or not: a missing shard removes its share only (its rays
// count as unsafe, its zones as absent). Samples no search could have sent are refused (false).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "tiki/common/pass_merge.hpp"
#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"

namespace tiki::decision {

inline constexpr int kZones = tiki_msg_MAX_RUN_ZONES;
inline constexpr double kUnsafeRay = -1e9;  // s: a ray's margin when its shard is missing

struct ShotRays {
  std::uint64_t frame_id = 0;
  model::Vec2 origin;        // m, the ball the rays start at
  double kick_speed = 0;     // m/s
  std::uint16_t shards = 0, shard_count = 0;
  std::vector<double> margin;  // s per ray across the mouth, post to post
};

class ShotMapMerger {
 public:
  bool add(const tiki_msg_ShotMap& m);
  std::optional<ShotRays> merged() const;

 private:
  struct Shard {
    std::uint16_t count = 0, rays = 0, first = 0;
    model::Vec2 origin;
    double kick_speed = 0;
    std::vector<double> margin;
  };
  std::uint64_t frame_ = 0;
  std::map<std::uint16_t, Shard> shards_;
};

struct ZoneGrid {
  int index = 0;                 // 0..3: zones I..IV
  model::RectT<double> area;
  int nx = 0, ny = 0;
  double step = 0;               // m
  model::Vec2 best;
  double best_score = 0;
  std::vector<float> scores;     // nx * ny, x fastest
  // The score of the grid point nearest p; nullopt outside the area.
  std::optional<double> score_at(model::Vec2 p) const;
  // The best grid point at least `clear` from q, and its score; nullopt when there is none.
  std::optional<std::pair<model::Vec2, double>> best_clear_of(model::Vec2 q, double clear) const;
};

struct RunGrid {
  std::uint64_t frame_id = 0;
  model::Vec2 ball;              // m, the ball the zones were laid around
  std::uint16_t shards = 0, shard_count = 0;
  std::array<std::optional<ZoneGrid>, kZones> zones;  // by index
};

class RunMapMerger {
 public:
  bool add(const tiki_msg_RunMap& m);
  std::optional<RunGrid> merged() const;

 private:
  std::uint64_t frame_ = 0;
  std::map<std::uint16_t, std::vector<ZoneGrid>> shards_;
  std::map<std::uint16_t, std::pair<std::uint16_t, model::Vec2>> heads_;  // shard: count, ball
};

// What the decider has of the three searches this frame (any may be null: never waited for).
struct Maps {
  const PassMapMerger::Merged* pass = nullptr;
  const ShotRays* shot = nullptr;
  const RunGrid* run = nullptr;
};

}  // namespace tiki::decision
