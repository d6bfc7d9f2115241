#include "tiki/radio/robot_specs.hpp"

#include "ssl_simulation_control.pb.h"
#include "tiki/proto/bytes.hpp"
#include "tiki/proto/sim_replies.hpp"

namespace tiki::radio {

std::vector<std::uint8_t> robot_specs_command(const Physics& physics, Team team) {
  ssl::SimulatorCommand cmd;
  for (int id = 0; id < model::kMaxRobotsPerTeam; ++id) {
    const model::RobotParams& r = physics.our_robot(id);
    ssl::RobotSpecs* s = cmd.mutable_config()->add_robot_specs();
    s->mutable_id()->set_id(static_cast<std::uint32_t>(id));
    s->mutable_id()->set_team(team == Team::Blue ? ssl::BLUE : ssl::YELLOW);
    s->set_radius(static_cast<float>(r.radius));
    s->set_height(static_cast<float>(r.height));
    s->set_center_to_dribbler(static_cast<float>(r.center_to_dribbler));
    s->set_max_linear_kick_speed(static_cast<float>(r.kick_flat_max));
    s->set_max_chip_kick_speed(static_cast<float>(r.kick_chip_max));
    auto* l = s->mutable_limits();
    l->set_vel_absolute_max(static_cast<float>(r.max_speed));
    l->set_acc_speedup_absolute_max(static_cast<float>(r.max_accel));
    l->set_acc_brake_absolute_max(static_cast<float>(r.max_brake));
    l->set_acc_speedup_angular_max(static_cast<float>(r.max_angular_accel));
  }
  return proto::to_bytes(cmd);
}

std::optional<std::vector<std::string>> robot_specs_reply(std::span<const std::uint8_t> bytes) {
  const auto errors = proto::read_simulator_response(bytes);
  if (!errors) return std::nullopt;
  std::vector<std::string> out;
  for (const auto& e : *errors) out.push_back(e.text());
  return out;
}

}  // namespace tiki::radio
