// tiki-radio: sends the newest control/command of every robot, at a fixed rate, to the robots (here:
// a simulator over the SSL simulation protocol) and publishes the replies as radio/feedback.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/radio/command_table.hpp"
#include "tiki/radio/sim_backend.hpp"

int main(int argc, char** argv) {
  using namespace tiki;
  Config cfg("radio", "sends every robot's newest control/command at a fixed rate; publishes "
                      "radio/feedback");
  auto& backend_name = cfg.add("backend", "sim", "-",
                               "sim: SSL simulation protocol over UDP (the only backend so far)");
  auto& our_color = cfg.add("our_color", "blue", "-",
                            "blue or yellow: which of the simulator's robot ports we command");
  auto& sim_address = cfg.add("sim_address", "127.0.0.1", "IPv4", "the simulator's address");
  auto& blue_port = cfg.add("sim_blue_port", 10301, "UDP port", "simulator's blue robot control");
  auto& yellow_port = cfg.add("sim_yellow_port", 10302, "UDP port",
                              "simulator's yellow robot control");
  auto& bind_address = cfg.add("bind_address", "127.0.0.1", "IPv4",
                               "local address the packets leave from (any free port)");
  auto& rate_hz = cfg.add("rate_hz", 100.0, "Hz", "how often every robot's command is sent");
  auto& timeout = cfg.add("command_timeout_s", 0.1, "s",
                          "a robot whose newest command is older than this is sent a stop", true);
  auto& max_speed = cfg.add("max_speed_mps", 4.0, "m/s",
                            "commands faster than this are dropped (|forward, left|)", true);
  auto& max_angular = cfg.add("max_angular_radps", 10.0, "rad/s",
                              "commands turning faster than this are dropped", true);
  auto& max_kick = cfg.add("max_kick_speed_mps", 6.5, "m/s",
                           "commands kicking harder than this are dropped", true);
  auto& chip_angle = cfg.add("chip_angle_deg", 45.0, "deg", "kick angle sent for a chip kick", true);
  auto& max_rpm = cfg.add("max_dribbler_rpm", 10000.0, "rpm",
                          "dribbler speed sent for dribbler 1.0 (scaled linearly)", true);
  auto& reply_timeout = cfg.add("response_timeout_s", 1.0, "s",
                                "no reply from the simulator for this long: degraded (0: never)",
                                true);

  // Outlives the Service, whose loop reads it from a helper thread until the loop is destroyed.
  UdpSocket sock;
  return run_service(cfg, argc, argv, [&](Service& svc) {
    if (backend_name() != "sim") {
      throw tiki::ConfigError("backend '" + backend_name() + "' is not known (sim)");
    }
    radio::Team team;
    if (our_color() == "blue") team = radio::Team::Blue;
    else if (our_color() == "yellow") team = radio::Team::Yellow;
    else throw tiki::ConfigError("our_color must be blue or yellow, not '" + our_color() + "'");
    if (!(rate_hz() > 0 && rate_hz() <= 1000)) throw tiki::ConfigError("rate_hz must be in (0, 1000]");
    const int port = team == radio::Team::Blue ? blue_port() : yellow_port();
    if (port < 1 || port > 65535) throw tiki::ConfigError("simulator port out of range");
    const Endpoint target{sim_address(), static_cast<std::uint16_t>(port)};
    const sockaddr_in target_addr = target.sockaddr();  // throws on a bad address
    sock = UdpSocket::bound(bind_address(), 0);

    auto limits = [&] {
      return radio::Limits{max_speed(), max_angular(), max_kick(), timeout()};
    };
    auto options = [&] { return radio::SimOptions{team, chip_angle(), max_rpm()}; };
    radio::CommandTable table(limits());
    radio::SimBackend backend(options());
    for (const char* key : {"command_timeout_s", "max_speed_mps", "max_angular_radps",
                            "max_kick_speed_mps"}) {
      cfg.on_change(key, [&] { table.set_limits(limits()); });
    }
    for (const char* key : {"chip_angle_deg", "max_dribbler_rpm"}) {
      cfg.on_change(key, [&] { backend.set_options(options()); });
    }

    dds::Reader<tiki_msg_RobotCommand> commands(svc.participant(), topics::control_command);
    dds::Writer<tiki_msg_RobotFeedback> feedback(svc.participant(), topics::radio_feedback);
    BadInput bad_replies("simulator " + target.str());

    svc.loop().on_data(commands, [&](std::vector<dds::Sample<tiki_msg_RobotCommand>>& samples) {
      const double now = steady_s();
      for (auto& s : samples) {
        if (!s.valid()) continue;  // a writer went away: staleness stops the robot
        const auto a = table.accept(*s, now);
        if (a.rejected) continue;  // counted and logged by the table
        if (a.first) {
          spdlog::info("robot {}: first command, now sent at {} Hz", s->robot_id, rate_hz());
        } else if (a.resumed) {
          spdlog::info("robot {}: commanded again", s->robot_id);
        }
      }
    });

    double first_send = -1;  // steady s
    double last_reply = -1;
    bool send_failing = false;
    std::set<std::string> reported;  // simulator errors already logged, by text
    auto update_health = [&](double now) {
      std::string problem;
      if (send_failing) {
        problem = "cannot send to " + target.str();
      } else if (reply_timeout() > 0 && first_send >= 0 &&
                 now - std::max(first_send, last_reply) > reply_timeout()) {
        problem = "no reply from the simulator at " + target.str();
      }
      svc.set_degraded(problem);
    };

    svc.loop().every(1.0 / rate_hz(), [&] {
      const double now = steady_s();
      const auto tick = table.tick(now);
      for (auto id : tick.went_stale) {
        spdlog::warn("robot {}: no command for {} s, sending stops", id, timeout());
      }
      if (tick.robots.empty()) return;
      const auto bytes = backend.encode(tick.robots);
      if (!sock.send_to(bytes, target_addr)) {
        if (!send_failing) spdlog::warn("send to {} failed: {}", target.str(), std::strerror(errno));
        send_failing = true;
      } else {
        if (send_failing) spdlog::info("sending to {} works again", target.str());
        send_failing = false;
        if (first_send < 0) first_send = now;
        double oldest = std::numeric_limits<double>::infinity();
        for (const auto& r : tick.robots) {
          if (!r.stop && r.t_issued > 0) oldest = std::min(oldest, r.t_issued);
        }
        svc.cycle_done(std::isfinite(oldest) ? now_s() - oldest : -1.0);
      }
      update_health(now);
    });

    svc.loop().on_datagram(sock.fd(), [&](std::span<const std::uint8_t> bytes,
                                          const sockaddr_in& from) {
      if (from.sin_addr.s_addr != target_addr.sin_addr.s_addr ||
          from.sin_port != target_addr.sin_port) {
        bad_replies.drop("unexpected_sender", Endpoint::from(from).str());
        return;
      }
      radio::Reply reply;
      std::string why;
      if (!backend.decode(bytes, now_s(), reply, why)) {
        bad_replies.drop("malformed_reply", why);
        return;
      }
      last_reply = steady_s();
      if (reply.dropped > 0) {
        bad_replies.drop("bad_feedback", std::to_string(reply.dropped) +
                                             " entries with a bad id or the other team's robot");
      }
      for (const auto& e : reply.errors) {
        // Once per distinct error; the table is bounded so a chatty simulator cannot grow it.
        if (reported.size() < 64 && reported.insert(e).second) {
          spdlog::warn("simulator reports: {}", e);
        }
      }
      for (const auto& f : reply.feedback) feedback.write(radio::to_msg(f));
    });

    spdlog::info("radio: {} backend, {} robots to {} at {} Hz, stop after {} s without a command",
                 backend.name(), our_color(), target.str(), rate_hz(), timeout());
    svc.run();
  });
}
