#include "tiki/radio/sim_backend.hpp"

#include <fmt/format.h>

#include "ssl_simulation_robot_control.pb.h"
#include "tiki/proto/bytes.hpp"
#include "tiki/proto/sim_replies.hpp"

namespace tiki::radio {

std::vector<std::uint8_t> SimBackend::encode(std::span<const RobotOutput> robots) const {
  ssl::RobotControl control;
  for (const RobotOutput& r : robots) {
    ssl::RobotCommand* c = control.add_robot_commands();
    c->set_id(r.id);
    auto* v = c->mutable_move_command()->mutable_local_velocity();
    v->set_forward(static_cast<float>(r.forward_mps));
    v->set_left(static_cast<float>(r.left_mps));
    v->set_angular(static_cast<float>(r.angular_radps));
    // Always explicit: a simulator keeps a robot's last kick and dribbler settings otherwise.
    c->set_kick_speed(static_cast<float>(r.kick == Kick::None ? 0.0 : r.kick_speed_mps));
    c->set_kick_angle(static_cast<float>(r.kick == Kick::Chip ? options_.chip_angle_deg : 0.0));
    c->set_dribbler_speed(static_cast<float>(r.dribbler * options_.max_dribbler_rpm));
  }
  return proto::to_bytes(control);
}

bool SimBackend::decode(std::span<const std::uint8_t> bytes, double t_received, Reply& out,
                        std::string& why) const {
  // Both forms: the id a plain number (grSim, ER-Force) or the league's RobotId.
  const auto reply = proto::read_robot_control_response(bytes);
  if (!reply) {
    why = fmt::format("{} bytes that are no RobotControlResponse", bytes.size());
    return false;
  }
  const ssl::Team ours = options_.team == Team::Blue ? ssl::BLUE : ssl::YELLOW;
  out.dropped += reply->without_id;
  for (const auto& fb : reply->feedback) {
    // The port says whose robots these are; a simulator that names the other team answers
    // someone else.
    const bool theirs = fb.team != ours && fb.team != ssl::UNKNOWN;
    if (fb.id > static_cast<unsigned>(kMaxRobotId) || theirs) {
      out.dropped++;
      continue;
    }
    Feedback f;
    f.id = static_cast<std::uint8_t>(fb.id);
    f.ball_in_dribbler = fb.dribbler_ball_contact;
    f.t_received = t_received;
    out.feedback.push_back(f);
  }
  for (const auto& e : reply->errors) out.errors.push_back(e.text());
  return true;
}

}  // namespace tiki::radio
