#include "tiki/radio/command_table.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace tiki::radio {

std::optional<Rejection> validate(const tiki_msg_RobotCommand& c, const Limits& limits) {
  if (c.robot_id > kMaxRobotId) {
    return Rejection{"unknown_robot_id", fmt::format("robot {} (ids are 0..{})", c.robot_id,
                                                     kMaxRobotId)};
  }
  for (double v : {c.vel_forward, c.vel_left, c.vel_angular, c.kick_speed, c.dribbler, c.t_issued}) {
    if (!std::isfinite(v)) {
      return Rejection{"non_finite", fmt::format("robot {}: NaN or infinite value", c.robot_id)};
    }
  }
  const double speed = std::hypot(c.vel_forward, c.vel_left);
  if (speed > limits.max_speed_mps) {
    return Rejection{"speed_over_limit", fmt::format("robot {}: {:.2f} m/s > {:.2f}", c.robot_id,
                                                     speed, limits.max_speed_mps)};
  }
  if (std::abs(c.vel_angular) > limits.max_angular_radps) {
    return Rejection{"angular_over_limit", fmt::format("robot {}: {:.2f} rad/s > {:.2f}", c.robot_id,
                                                       c.vel_angular, limits.max_angular_radps)};
  }
  if (c.kick_kind != tiki_msg_KICK_NONE && c.kick_kind != tiki_msg_KICK_FLAT &&
      c.kick_kind != tiki_msg_KICK_CHIP) {
    return Rejection{"bad_kick_kind", fmt::format("robot {}: kick kind {}", c.robot_id,
                                                  static_cast<int>(c.kick_kind))};
  }
  if (c.kick_speed < 0 || c.kick_speed > limits.max_kick_speed_mps) {
    return Rejection{"kick_out_of_range", fmt::format("robot {}: kick {:.2f} m/s (0..{:.2f})",
                                                      c.robot_id, c.kick_speed,
                                                      limits.max_kick_speed_mps)};
  }
  if (c.dribbler < 0 || c.dribbler > 1) {
    return Rejection{"dribbler_out_of_range", fmt::format("robot {}: dribbler {:.2f} (0..1)",
                                                          c.robot_id, c.dribbler)};
  }
  return std::nullopt;
}

CommandTable::Accepted CommandTable::accept(const tiki_msg_RobotCommand& cmd, double now_s) {
  Accepted a;
  a.rejected = validate(cmd, limits_);
  if (a.rejected) {
    bad_.drop(a.rejected->kind, a.rejected->detail);
    return a;
  }
  Entry& e = robots_[cmd.robot_id];
  a.first = !e.known;
  a.resumed = e.known && e.stale;
  e.known = true;
  e.stale = false;
  e.cmd = cmd;
  e.received = now_s;
  // A kick asked for stays pending until one packet carried it, even if a newer sample without a
  // kick arrives before the next tick (a writer faster than the radio must not lose kicks).
  if (cmd.kick_kind != tiki_msg_KICK_NONE && cmd.kick_speed > 0) {
    e.pending_kick = cmd.kick_kind == tiki_msg_KICK_CHIP ? Kick::Chip : Kick::Flat;
    e.pending_kick_speed = cmd.kick_speed;
  }
  return a;
}

bool CommandTable::stop_due(double now_s) const {
  return std::any_of(robots_.begin(), robots_.end(), [&](const Entry& e) {
    return e.known && !e.stale && now_s - e.received > limits_.command_timeout_s;
  });
}

CommandTable::Tick CommandTable::tick(double now_s) {
  Tick t;
  for (std::size_t id = 0; id < robots_.size(); ++id) {
    Entry& e = robots_[id];
    if (!e.known) continue;
    RobotOutput out;
    out.id = static_cast<std::uint8_t>(id);
    if (now_s - e.received > limits_.command_timeout_s) {
      if (!e.stale) {
        e.stale = true;
        t.went_stale.push_back(out.id);
      }
      e.pending_kick = Kick::None;  // a kick is never sent late
      out.stop = true;
      out.halt = halted_;
      t.robots.push_back(out);
      continue;
    }
    if (halted_) {
      e.pending_kick = Kick::None;  // a kick asked for before or during HALT never goes out
      out.stop = true;
      out.halt = true;
      out.charge = charge_ && charge_in_halt_;
      t.robots.push_back(out);
      continue;
    }
    out.charge = charge_;
    out.forward_mps = e.cmd.vel_forward;
    out.left_mps = e.cmd.vel_left;
    out.angular_radps = e.cmd.vel_angular;
    out.dribbler = e.cmd.dribbler;
    out.t_issued = e.cmd.t_issued;
    out.t_capture = e.cmd.t_capture;
    if (e.pending_kick != Kick::None) {
      out.kick = e.pending_kick;
      out.kick_speed_mps = e.pending_kick_speed;
      e.pending_kick = Kick::None;
    }
    t.robots.push_back(out);
  }
  return t;
}

std::size_t CommandTable::size() const {
  std::size_t n = 0;
  for (const auto& e : robots_) n += e.known ? 1 : 0;
  return n;
}

}  // namespace tiki::radio
