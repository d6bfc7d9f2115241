// tiki-radio: sends the newest control/command of every robot, at a fixed rate, to the robots and
// publishes their replies as radio/feedback. Backends: the serial radio dongle (firmware/protocol
// over a serial line), a simulator over the SSL simulation protocol, grSim's legacy command port.
// Safety: a stale command becomes a stop, HALT (game/referee) stops every robot at once, and a
// command with NaN or out-of-range values is counted and dropped (CommandTable).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/radio/command_table.hpp"
#include "tiki/radio/grsim_backend.hpp"
#include "tiki/radio/serial_backend.hpp"
#include "tiki/radio/serial_port.hpp"
#include "tiki/radio/sim_backend.hpp"

int main(int argc, char** argv) {
  using namespace tiki;
  Config cfg("radio", "sends every robot's newest control/command at a fixed rate; publishes "
                      "radio/feedback");
  auto& backend_name = cfg.add("backend", "sim", "-",
                               "sim: SSL simulation protocol over UDP; serial: the radio dongle "
                               "on a serial line; grsim: grSim's legacy command port");
  auto& our_color = cfg.add("our_color", "blue", "-",
                            "blue or yellow: which of the simulator's robot ports we command");
  auto& sim_address = cfg.add("sim_address", "127.0.0.1", "IPv4", "the simulator's address");
  auto& blue_port = cfg.add("sim_blue_port", 10301, "UDP port", "simulator's blue robot control");
  auto& yellow_port = cfg.add("sim_yellow_port", 10302, "UDP port",
                              "simulator's yellow robot control");
  auto& grsim_address = cfg.add("grsim_address", "127.0.0.1", "IPv4", "grSim's address");
  auto& grsim_port = cfg.add("grsim_port", 20011, "UDP port", "grSim's legacy command port");
  auto& bind_address = cfg.add("bind_address", "127.0.0.1", "IPv4",
                               "local address the packets leave from (any free port)");
  auto& serial_device = cfg.add("serial_device", "/dev/ttyACM0", "path",
                                "the radio dongle's serial device");
  auto& serial_baud = cfg.add("serial_baud", 460800, "baud",
                              "the serial line's speed (USB dongles ignore it)");
  auto& serial_retry = cfg.add("serial_retry_s", 1.0, "s",
                               "a dongle that cannot be opened or went away is tried again after "
                               "this long");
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
  auto& charge = cfg.add("charge_kickers", true, "-",
                         "robots with a fresh command may charge their kickers (serial)", true);
  auto& charge_in_halt = cfg.add("charge_in_halt", false, "-",
                                 "and may go on charging during HALT (serial)", true);
  auto& reply_timeout = cfg.add("response_timeout_s", 1.0, "s",
                                "no reply from the simulator or the robots for this long: "
                                "degraded (0: never; grsim sends none)",
                                true);

  // Outlives the Service, whose loop reads it from a helper thread until the loop is destroyed.
  UdpSocket sock;
  return run_service(cfg, argc, argv, [&](Service& svc) {
    enum class Link { Sim, Serial, GrSim };
    Link link;
    if (backend_name() == "sim") link = Link::Sim;
    else if (backend_name() == "serial") link = Link::Serial;
    else if (backend_name() == "grsim") link = Link::GrSim;
    else throw ConfigError("backend '" + backend_name() + "' is not known (sim, serial, grsim)");
    radio::Team team;
    if (our_color() == "blue") team = radio::Team::Blue;
    else if (our_color() == "yellow") team = radio::Team::Yellow;
    else throw ConfigError("our_color must be blue or yellow, not '" + our_color() + "'");
    if (!(rate_hz() > 0 && rate_hz() <= 1000)) throw ConfigError("rate_hz must be in (0, 1000]");

    Endpoint target;
    sockaddr_in target_addr{};
    if (link == Link::Serial) {
      if (!radio::SerialPort::baud_supported(serial_baud())) {
        throw ConfigError("serial_baud " + std::to_string(serial_baud()) + " is not supported");
      }
    } else {
      const int port = link == Link::GrSim ? grsim_port()
                       : team == radio::Team::Blue ? blue_port()
                                                   : yellow_port();
      if (port < 1 || port > 65535) throw ConfigError("target port out of range");
      target = {link == Link::GrSim ? grsim_address() : sim_address(),
                static_cast<std::uint16_t>(port)};
      target_addr = target.sockaddr();  // throws on a bad address
      sock = UdpSocket::bound(bind_address(), 0);
    }
    const std::string link_name = link == Link::Serial ? serial_device() : target.str();

    auto limits = [&] {
      return radio::Limits{max_speed(), max_angular(), max_kick(), timeout()};
    };
    radio::CommandTable table(limits());
    table.set_charging(charge(), charge_in_halt());
    for (const char* key : {"command_timeout_s", "max_speed_mps", "max_angular_radps",
                            "max_kick_speed_mps"}) {
      cfg.on_change(key, [&] { table.set_limits(limits()); });
    }
    for (const char* key : {"charge_kickers", "charge_in_halt"}) {
      cfg.on_change(key, [&] { table.set_charging(charge(), charge_in_halt()); });
    }

    auto sim_options = [&] { return radio::SimOptions{team, chip_angle(), max_rpm()}; };
    auto grsim_options = [&] { return radio::GrSimOptions{team, chip_angle(), 0.0}; };
    std::unique_ptr<radio::Backend> backend;
    radio::SimBackend* sim = nullptr;
    radio::GrSimBackend* grsim = nullptr;
    if (link == Link::Sim) {
      auto b = std::make_unique<radio::SimBackend>(sim_options());
      sim = b.get();
      backend = std::move(b);
    } else if (link == Link::GrSim) {
      auto b = std::make_unique<radio::GrSimBackend>(grsim_options());
      grsim = b.get();
      backend = std::move(b);
    } else {
      backend = std::make_unique<radio::SerialBackend>();
    }
    for (const char* key : {"chip_angle_deg", "max_dribbler_rpm"}) {
      cfg.on_change(key, [&] {
        if (sim != nullptr) sim->set_options(sim_options());
        if (grsim != nullptr) grsim->set_options(grsim_options());
      });
    }

    dds::Reader<tiki_msg_RobotCommand> commands(svc.participant(), topics::control_command);
    dds::Reader<tiki_msg_RefereeState> referee(svc.participant(), topics::game_referee);
    dds::Writer<tiki_msg_RobotFeedback> feedback(svc.participant(), topics::radio_feedback);
    BadInput bad_replies(link_name);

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
    std::set<std::string> reported;  // peer errors already logged, by text
    auto update_health = [&](double now) {
      std::string problem;
      if (send_failing) {
        problem = "cannot send to " + link_name;
      } else if (link != Link::GrSim && reply_timeout() > 0 && first_send >= 0 &&
                 now - std::max(first_send, last_reply) > reply_timeout()) {
        problem = link == Link::Serial ? "no feedback from the robots on " + link_name
                                       : "no reply from the simulator at " + link_name;
      }
      svc.set_degraded(problem);
    };

    auto handle_reply = [&](std::span<const std::uint8_t> bytes) {
      radio::Reply reply;
      std::string why;
      if (!backend->decode(bytes, now_s(), reply, why)) {
        bad_replies.drop("malformed_reply", why);
        return;
      }
      last_reply = steady_s();
      if (reply.dropped > 0) {
        bad_replies.drop("bad_feedback", std::to_string(reply.dropped) +
                                             " entries with a bad id or the other team's robot");
      }
      for (const auto& e : reply.errors) {
        // Once per distinct error; the table is bounded so a chatty peer cannot grow it.
        if (reported.size() < 64 && reported.insert(e).second) {
          spdlog::warn("{} reports: {}", link == Link::Serial ? "robot link" : "simulator", e);
        }
      }
      for (const auto& f : reply.feedback) feedback.write(radio::to_msg(f));
    };

    // The serial line: opened (and reopened) from the send tick, read on every tick.
    radio::SerialPort serial;
    radio::FrameStream stream;
    double next_open = 0;
    bool open_failing = false;
    std::vector<std::uint8_t> received;
    auto serial_io = [&](double now) {
      if (!serial.is_open() && now >= next_open) {
        try {
          serial = radio::SerialPort::open(serial_device(), serial_baud());
          spdlog::info("serial: {} open at {} baud", serial_device(), serial_baud());
          open_failing = false;
        } catch (const std::exception& e) {
          if (!open_failing) spdlog::warn("serial: {}; trying again every {} s", e.what(), serial_retry());
          open_failing = true;
          next_open = now + serial_retry();
        }
      }
      received.clear();
      if (serial.is_open() && !serial.read_available(received)) {
        spdlog::warn("serial: reading {} failed: {}; reopening", serial_device(), std::strerror(errno));
        serial.close();
        next_open = now + serial_retry();
      }
      const std::uint32_t errors_before = stream.errors();
      stream.push(received, handle_reply);
      if (stream.errors() > errors_before) {
        bad_replies.drop("bad_serial_frame", std::to_string(stream.errors() - errors_before) +
                                                 " frames with bad COBS or length");
      }
    };

    bool line_full = false;
    auto send_tick = [&] {
      const double now = steady_s();
      const auto tick = table.tick(now);
      for (auto id : tick.went_stale) {
        spdlog::warn("robot {}: no command for {} s, sending stops", id, timeout());
      }
      if (link == Link::Serial) serial_io(now);
      if (tick.robots.empty()) {
        update_health(now);
        return;
      }
      const auto bytes = backend->encode(tick.robots);
      bool ok;
      if (link == Link::Serial) {
        ok = serial.is_open() && serial.write_all(bytes);
        if (!ok && serial.is_open() && errno == EAGAIN) {
          if (!line_full) spdlog::warn("serial: {} cannot take a tick's frames: dropped", serial_device());
          line_full = true;
          ok = true;  // the line is there, only slow: not a failure to report as one
        } else if (!ok && serial.is_open()) {
          spdlog::warn("serial: writing {} failed: {}; reopening", serial_device(), std::strerror(errno));
          serial.close();
          next_open = now + serial_retry();
        } else if (ok) {
          line_full = false;
        }
      } else {
        ok = sock.send_to(bytes, target_addr);
      }
      if (!ok) {
        if (!send_failing && link != Link::Serial) {
          spdlog::warn("send to {} failed: {}", link_name, std::strerror(errno));
        }
        send_failing = true;
      } else {
        if (send_failing) spdlog::info("sending to {} works again", link_name);
        send_failing = false;
        if (first_send < 0) first_send = now;
        double oldest = std::numeric_limits<double>::infinity();
        for (const auto& r : tick.robots) {
          if (!r.stop && r.t_issued > 0) oldest = std::min(oldest, r.t_issued);
        }
        svc.cycle_done(std::isfinite(oldest) ? now_s() - oldest : -1.0);
      }
      update_health(now);
    };
    svc.loop().every(1.0 / rate_hz(), send_tick);

    // HALT: every robot stops now, not at the next tick.
    svc.loop().on_data(referee, [&](std::vector<dds::Sample<tiki_msg_RefereeState>>& samples) {
      for (auto& s : samples) {
        if (!s.valid()) continue;
        const bool halt = s->command == tiki_msg_CMD_HALT;
        if (halt == table.halted()) continue;
        table.set_halt(halt);
        if (halt) {
          spdlog::warn("HALT: stopping every robot");
          send_tick();
        } else {
          spdlog::info("HALT is over: robots follow their commands again");
        }
      }
    });

    if (link != Link::Serial) {
      svc.loop().on_datagram(sock.fd(), [&](std::span<const std::uint8_t> bytes,
                                            const sockaddr_in& from) {
        if (from.sin_addr.s_addr != target_addr.sin_addr.s_addr ||
            from.sin_port != target_addr.sin_port) {
          bad_replies.drop("unexpected_sender", Endpoint::from(from).str());
          return;
        }
        handle_reply(bytes);
      });
    }

    spdlog::info("radio: {} backend, {} robots to {} at {} Hz, stop after {} s without a command",
                 backend->name(), our_color(), link_name, rate_hz(), timeout());
    svc.run();
  });
}
