#include "tiki/decision/debug.hpp"

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::decision {

void to_msg(const Debug& d, const std::string& decider, const tiki_msg_WorldState& world,
            double t_decided, tiki_msg_DecisionDebug& out) {
  set_str(out.decider, decider);
  out.frame_id = world.frame_id;
  out.t_capture = world.t_capture;
  out.t_decided = t_decided;
  set_str(out.phase, d.phase);
  clear(out.roles);
  for (const auto& r : d.roles) {
    if (out.roles._length >= tiki_msg_MAX_ROBOTS_PER_TEAM) break;
    tiki_msg_RoleAssignment a{};
    a.robot_id = static_cast<std::uint8_t>(r.robot);
    a.role = r.role;
    a.zone = static_cast<std::uint8_t>(r.zone);
    a.target = msg(r.target);
    push(out.roles, a);
  }
  out.choice = d.choice;
  set_str(out.reason, d.reason);
  out.has_shot = d.has_shot;
  out.shot_target = msg(d.shot_target);
  out.shot_open_angle = d.shot_open_angle;
  out.shot_margin = d.shot_margin;
  out.has_pass = d.pass.has_value();
  out.pass = d.pass ? *d.pass : tiki_msg_PassCandidate{};
  out.pass_held_frames = d.pass_held_frames;
  out.kick_wait = d.kick_wait;
  clear(out.zones);
  clear(out.zone_best);
  for (std::size_t i = 0; i < d.zones.size() && i < tiki_msg_MAX_RUN_ZONES; ++i) {
    push(out.zones, tiki_msg_Rect{msg(d.zones[i].min), msg(d.zones[i].max)});
    push(out.zone_best, msg(i < d.zone_best.size() ? d.zone_best[i] : model::Vec2{}));
  }
  out.pass_map_fresh = d.pass_map_fresh;
  out.pass_shards = d.pass_shards;
  out.pass_shard_count = d.pass_shard_count;
  out.shot_map_fresh = d.shot_map_fresh;
  out.run_map_fresh = d.run_map_fresh;
  out.degraded = d.degraded;
}

}  // namespace tiki::decision
