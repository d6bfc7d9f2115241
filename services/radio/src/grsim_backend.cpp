#include "tiki/radio/grsim_backend.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grSim_Packet.pb.h"
#include "tiki/proto/bytes.hpp"

namespace tiki::radio {

std::vector<std::uint8_t> GrSimBackend::encode(std::span<const RobotOutput> robots) const {
  ssl::grSim_Packet packet;
  auto* commands = packet.mutable_commands();
  commands->set_isteamyellow(options_.team == Team::Yellow);
  double newest = 0;
  const double chip = options_.chip_angle_deg * std::numbers::pi / 180.0;
  for (const RobotOutput& r : robots) {
    auto* c = commands->add_robot_commands();
    c->set_id(r.id);
    c->set_veltangent(static_cast<float>(r.forward_mps));
    c->set_velnormal(static_cast<float>(r.left_mps));
    c->set_velangular(static_cast<float>(r.angular_radps));
    const double kick = r.kick == Kick::None ? 0.0 : r.kick_speed_mps;
    c->set_kickspeedx(static_cast<float>(r.kick == Kick::Chip ? kick * std::cos(chip) : kick));
    c->set_kickspeedz(static_cast<float>(r.kick == Kick::Chip ? kick * std::sin(chip) : 0.0));
    c->set_spinner(!r.stop && r.dribbler > options_.dribbler_on_above);
    c->set_wheelsspeed(false);
    newest = std::max(newest, r.t_issued);
  }
  commands->set_timestamp(newest);
  return proto::to_bytes(packet);
}

bool GrSimBackend::decode(std::span<const std::uint8_t> bytes, double, Reply&,
                          std::string& why) const {
  why = std::to_string(bytes.size()) + " bytes on grSim's command socket, which gets no replies";
  return false;
}

}  // namespace tiki::radio
