// What a decider decided for one world state, and why: kept as plain C++ while deciding, written
// as decision/debug (decision.idl) once per world state.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"

namespace tiki::decision {

struct RoleNote {
  int robot = 0;
  tiki_msg_Role role = tiki_msg_ROLE_NONE;
  int zone = 0;              // a runner's zone, 1..4
  model::Vec2 target;
};

struct Debug {
  std::string phase;
  std::vector<RoleNote> roles;
  tiki_msg_AttackChoice choice = tiki_msg_CHOICE_NONE;
  std::string reason;
  bool has_shot = false;
  model::Vec2 shot_target;
  double shot_open_angle = 0, shot_margin = 0;
  std::optional<tiki_msg_PassCandidate> pass;
  std::uint32_t pass_held_frames = 0;
  double kick_wait = 0;      // s
  std::vector<model::RectT<double>> zones;
  std::vector<model::Vec2> zone_best;
  bool pass_map_fresh = false, shot_map_fresh = false, run_map_fresh = false;
  std::uint16_t pass_shards = 0, pass_shard_count = 0;  // in the fresh pass map: answered, of how many
  std::uint32_t degraded = 0;

  const RoleNote* role_of(int robot) const {
    for (const auto& r : roles) {
      if (r.robot == robot) return &r;
    }
    return nullptr;
  }
};

// Fills out (its sequences cleared first; their buffers reused).
void to_msg(const Debug& d, const std::string& decider, const tiki_msg_WorldState& world,
            double t_decided, tiki_msg_DecisionDebug& out);

}  // namespace tiki::decision
