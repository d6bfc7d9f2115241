#include "tiki/radio/radio.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "tiki/common/config.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/radio/grsim_backend.hpp"
#include "tiki/radio/serial_backend.hpp"
#include "tiki/radio/sim_backend.hpp"

namespace tiki::radio {

namespace {

std::unique_ptr<Backend> make_backend(LinkKind kind, Team team) {
  switch (kind) {
    case LinkKind::Sim: return std::make_unique<SimBackend>(SimOptions{team});
    case LinkKind::GrSim: return std::make_unique<GrSimBackend>(GrSimOptions{team});
    case LinkKind::Serial: break;
  }
  return std::make_unique<SerialBackend>();
}

}  // namespace

Radio::Radio(const Settings& settings, const Physics& physics, Link& link, Outputs outputs,
             Clock clock)
    : settings_(settings),
      robot_max_speed_mps_(physics.ours.max_speed),
      ball_max_speed_mps_(physics.ball.max_speed),
      chip_angle_deg_(physics.ours.chip_elevation * 180.0 / std::numbers::pi),
      link_(link),
      out_(std::move(outputs)),
      clock_(std::move(clock)),
      kind_(link_kind(settings.link)),
      team_(our_team(settings.link)),
      backend_(make_backend(kind_, team_)),
      table_(limits()),
      bad_replies_(link.name()) {
  if (!(settings_.rate_hz > 0 && settings_.rate_hz <= 1000)) {
    throw ConfigError("rate_hz must be in (0, 1000]");
  }
  if (settings_.send_on != "set" && settings_.send_on != "tick") {
    throw ConfigError("send_on must be set or tick, not '" + settings_.send_on + "'");
  }
  if (!(settings_.set_wait_s >= 0 && settings_.set_wait_s <= 0.1 && settings_.resend_s > 0)) {
    throw ConfigError("set_wait_s must be in [0, 0.1] and resend_s > 0");
  }
  apply_settings();
}

Radio::~Radio() = default;

Limits Radio::limits() const {
  return {robot_max_speed_mps_ + settings_.speed_margin_mps, settings_.max_angular_radps,
          ball_max_speed_mps_, settings_.command_timeout_s};
}

// Live parameters change `settings_` between calls: what the table and backend hold follows it.
void Radio::apply_settings() {
  table_.set_limits(limits());
  table_.set_charging(settings_.charge_kickers, settings_.charge_in_halt);
  if (auto* sim = dynamic_cast<SimBackend*>(backend_.get())) {
    sim->set_options({team_, chip_angle_deg_, settings_.max_dribbler_rpm});
  } else if (auto* grsim = dynamic_cast<GrSimBackend*>(backend_.get())) {
    grsim->set_options({team_, chip_angle_deg_, 0.0});
  }
}

void Radio::on_command(const tiki_msg_RobotCommand& cmd) {
  table_.set_limits(limits());
  const auto a = table_.accept(cmd, clock_.steady());
  if (a.rejected) return;  // counted and logged by the table
  if (a.first) {
    spdlog::info("robot {}: first command, now sent at {} Hz", cmd.robot_id, settings_.rate_hz);
  } else if (a.resumed) {
    spdlog::info("robot {}: commanded again", cmd.robot_id);
  }
  if (!reactive()) return;
  const double now = clock_.steady();
  if (!set_open_ || cmd.frame_id != set_frame_) {  // the first command of a frame's set
    set_open_ = true;
    set_frame_ = cmd.frame_id;
    set_in_ = 0;
    set_first_ = now;
    if (cmd.set_size > 1 && out_.wake_after) out_.wake_after(settings_.set_wait_s);
  }
  if (++set_in_ >= cmd.set_size) {
    set_open_ = false;
    send();
  }
}

void Radio::on_wake() {
  if (!set_open_ || clock_.steady() - set_first_ < settings_.set_wait_s * (1 - 1e-9)) return;
  set_open_ = false;  // some of the set never came (dropped, or a robot left the state)
  send();
}

void Radio::on_referee(const tiki_msg_RefereeState& referee) {
  const bool halt = referee.command == tiki_msg_CMD_HALT;
  if (halt == table_.halted()) return;
  table_.set_halt(halt);
  if (halt) {
    spdlog::warn("HALT: stopping every robot");
    send();
  } else {
    spdlog::info("HALT is over: robots follow their commands again");
  }
}

void Radio::on_datagram(std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
  if (!link_.is_peer(from)) {
    bad_replies_.drop("unexpected_sender", Endpoint::from(from).str());
    return;
  }
  on_reply(bytes);
}

void Radio::on_reply(std::span<const std::uint8_t> bytes) {
  Reply reply;
  std::string why;
  if (!backend_->decode(bytes, clock_.wall(), reply, why)) {
    bad_replies_.drop("malformed_reply", why);
    return;
  }
  last_reply_ = clock_.steady();
  if (reply.dropped > 0) {
    bad_replies_.drop("bad_feedback", std::to_string(reply.dropped) +
                                          " entries with a bad id or the other team's robot");
  }
  for (const auto& e : reply.errors) {
    // Once per kind: a simulator's error code (it repeats one error for every robot and tick), a
    // robot's own fault; the set is bounded so a chatty peer cannot grow it.
    const std::string kind = kind_ == LinkKind::Serial ? e : e.substr(0, e.find(':'));
    if (reported_.size() < 64 && reported_.insert(kind).second) {
      spdlog::warn("{} reports: {}", kind_ == LinkKind::Serial ? "robot link" : "simulator", e);
    }
  }
  if (out_.feedback) {
    for (const auto& f : reply.feedback) out_.feedback(f);
  }
}

void Radio::tick() {
  const double now = clock_.steady();
  if (reactive() && last_send_ >= 0 && now - last_send_ < settings_.resend_s && !table_.stop_due(now)) {
    receive(now);  // a packet went out lately and no stop is due: only the replies and the health
    update_health(now);
    return;
  }
  send();
}

void Radio::receive(double now) {
  link_.receive(now, [this](std::span<const std::uint8_t> bytes) { on_reply(bytes); });
}

void Radio::send() {
  apply_settings();
  const double now = clock_.steady();
  last_send_ = now;
  const auto tick = table_.tick(now);
  for (auto id : tick.went_stale) {
    spdlog::warn("robot {}: no command for {} s, sending stops", id, settings_.command_timeout_s);
  }
  receive(now);
  if (tick.robots.empty()) {
    update_health(now);
    return;
  }
  if (!link_.send(backend_->encode(tick.robots), now)) {
    send_failing_ = true;  // the link logs why
  } else {
    if (send_failing_) spdlog::info("sending to {} works again", link_.name());
    send_failing_ = false;
    if (first_send_ < 0) first_send_ = now;
    ++packets_;
    double oldest = std::numeric_limits<double>::infinity();
    for (const auto& r : tick.robots) {
      const double t = r.t_capture > 0 ? r.t_capture : r.t_issued;
      if (!r.stop && t > 0) oldest = std::min(oldest, t);
    }
    if (out_.sent) out_.sent(std::isfinite(oldest) ? clock_.wall() - oldest : -1.0);
  }
  update_health(now);
}

void Radio::update_health(double now) {
  std::string problem;
  const std::string silence = link_.silence_problem();
  if (send_failing_) {
    problem = "cannot send to " + link_.name();
  } else if (!silence.empty() && settings_.response_timeout_s > 0 && first_send_ >= 0 &&
             now - std::max(first_send_, last_reply_) > settings_.response_timeout_s) {
    problem = silence;
  }
  if (out_.health) out_.health(problem);
}

std::string Radio::summary() const {
  const Limits l = limits();
  return fmt::format("radio: {} backend, {} robots to {} at {} Hz, stop after {} s without a "
                     "command; commands up to {} m/s and {} rad/s, kicks up to {} m/s",
                     backend_->name(), settings_.link.our_color, link_.name(), settings_.rate_hz,
                     l.command_timeout_s, l.max_speed_mps, l.max_angular_radps,
                     l.max_kick_speed_mps);
}

}  // namespace tiki::radio
