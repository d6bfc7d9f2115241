#include "tiki/radio/serial_backend.hpp"

#include <fmt/format.h>

namespace tiki::radio {

protocol::Command SerialBackend::to_command(const RobotOutput& r) {
  protocol::Command c;
  c.id = r.id;
  c.stop = r.stop;
  c.charge = r.charge;
  if (r.stop) return c;
  c.forward_mps = static_cast<float>(r.forward_mps);
  c.left_mps = static_cast<float>(r.left_mps);
  c.turn_radps = static_cast<float>(r.angular_radps);
  c.kick = r.kick == Kick::Flat   ? protocol::KickKind::Flat
           : r.kick == Kick::Chip ? protocol::KickKind::Chip
                                  : protocol::KickKind::None;
  c.kick_speed_mps = c.kick == protocol::KickKind::None ? 0.0F : static_cast<float>(r.kick_speed_mps);
  c.dribbler = static_cast<float>(r.dribbler);
  return c;
}

std::vector<std::uint8_t> SerialBackend::encode(std::span<const RobotOutput> robots) const {
  std::vector<std::uint8_t> out;
  if (robots.empty()) return out;
  bool halt = false;
  for (const auto& r : robots) halt = halt || r.halt;
  out.reserve(1 + (robots.size() / protocol::kSlotsPerFrame + 1) *
                      (protocol::cobs_max_encoded(protocol::kFrameSize) + 1));
  out.push_back(protocol::kDelimiter);
  for (std::size_t first = 0; first < robots.size(); first += protocol::kSlotsPerFrame) {
    protocol::CommandFrame f;
    f.sequence = sequence_++;
    f.halt = halt;
    for (std::size_t i = first; i < robots.size() && f.count < protocol::kSlotsPerFrame; ++i) {
      f.robots[f.count++] = to_command(robots[i]);
    }
    const protocol::Frame bytes = protocol::encode(f);
    std::uint8_t encoded[protocol::cobs_max_encoded(protocol::kFrameSize)];
    const std::size_t n = protocol::cobs_encode(bytes.data(), bytes.size(), encoded);
    out.insert(out.end(), encoded, encoded + n);
    out.push_back(protocol::kDelimiter);
  }
  return out;
}

bool SerialBackend::decode(std::span<const std::uint8_t> frame, double t_received, Reply& out,
                           std::string& why) const {
  protocol::FeedbackFrame f;
  const protocol::DecodeError e = protocol::decode(frame.data(), frame.size(), f);
  if (e != protocol::DecodeError::None) {
    protocol::FrameKind kind;
    // Our own command frames echoed by a dongle in loopback mode are not a robot's fault.
    why = protocol::peek_kind(frame.data(), frame.size(), kind) && kind == protocol::FrameKind::Command
              ? "a command frame where feedback was expected"
              : fmt::format("{}-byte frame: {}", frame.size(), protocol::to_string(e));
    return false;
  }
  for (std::uint8_t i = 0; i < f.count; ++i) {
    const protocol::Feedback& b = f.robots[i];
    Feedback fb;
    fb.id = b.id;
    fb.ball_in_dribbler = b.ball_in_dribbler;
    fb.kick_done = b.kick_done;
    fb.battery_v = b.battery_v;
    fb.capacitor_v = b.capacitor_v;
    fb.packets_lost = b.packets_lost;
    fb.t_received = t_received;
    out.feedback.push_back(fb);
    switch (b.fault) {
      case protocol::Fault::None: break;
      case protocol::Fault::Tipped: out.errors.push_back(fmt::format("robot {}: tipped over", b.id)); break;
      case protocol::Fault::NotFinite:
        out.errors.push_back(fmt::format("robot {}: non-finite value, motors off", b.id));
        break;
      case protocol::Fault::LowBattery:
        out.errors.push_back(fmt::format("robot {}: low battery, kicker discharged", b.id));
        break;
    }
  }
  return true;
}

void FrameStream::push(std::span<const std::uint8_t> bytes,
                       const std::function<void(std::span<const std::uint8_t>)>& on_frame) {
  for (std::uint8_t b : bytes) {
    if (receiver_.push(b)) on_frame({receiver_.data(), receiver_.size()});
  }
}

}  // namespace tiki::radio
