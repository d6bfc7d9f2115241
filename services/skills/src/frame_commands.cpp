#include "tiki/skills/frame_commands.hpp"

#include "tiki/common/seq.hpp"

namespace tiki::skills {

bool FrameCommands::set_intent(const tiki_msg_RobotIntent& intent) {
  if (intent.robot_id >= model::kMaxRobotsPerTeam) return false;
  intent_[intent.robot_id] = intent;  // plain struct: no sequences inside
  decider_ = str(intent.decider);
  return true;
}

std::vector<tiki_msg_RobotCommand> FrameCommands::on_world(const tiki_msg_WorldState& world,
                                                           double now) {
  std::vector<tiki_msg_RobotCommand> out;
  for (const auto& r : view(world.ours)) {
    if (r.id >= model::kMaxRobotsPerTeam) continue;
    const double dt = last_sent_[r.id] > 0 ? now - last_sent_[r.id] : 0.0;
    last_sent_[r.id] = now;
    out.push_back(intent_[r.id] ? motion_.command(r, *intent_[r.id], world.ball, now, dt)
                                : Motion::stop(r.id, now));
  }
  for (auto& c : out) {
    c.frame_id = world.frame_id;
    c.t_capture = world.t_capture;
    c.set_size = static_cast<std::uint8_t>(out.size());
  }
  return out;
}

}  // namespace tiki::skills
