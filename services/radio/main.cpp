// tiki-radio: sends the newest control/command of every robot to the robots as soon as a world
// state's commands are all in (a timer resends on silence), and publishes their replies as
// radio/feedback. Backends: the serial radio dongle (firmware/protocol
// over a serial line), a simulator over the SSL simulation protocol, grSim's legacy command port.
// Safety: a stale command becomes a stop, HALT (game/referee) stops every robot at once, and a
// command with NaN or out-of-range values is counted and dropped. The logic is tiki::radio::Radio;
// this file declares the parameters and wires it to DDS, the link and the send timer.
#include <spdlog/spdlog.h>

#include "tiki/common/physics.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/service.hpp"
#include <optional>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tiki/common/udp.hpp"
#include "tiki/radio/radio.hpp"
#include "tiki/radio/robot_specs.hpp"

int main(int argc, char** argv) {
  using namespace tiki;
  Config cfg("radio", "sends every robot's newest control/command as soon as a world state's "
                      "commands are in; publishes radio/feedback");
  radio::Settings s;
  radio::LinkSettings& l = s.link;
  cfg.bind("backend", l.backend, "-",
           "sim: SSL simulation protocol over UDP; serial: the radio dongle on a serial line; "
           "grsim: grSim's legacy command port");
  cfg.bind("our_color", l.our_color, "-", "blue or yellow: which of the simulator's robot ports we command");
  cfg.bind("sim_address", l.sim_address, "IPv4", "the simulator's address");
  cfg.bind("sim_blue_port", l.sim_blue_port, "UDP port", "simulator's blue robot control");
  cfg.bind("sim_yellow_port", l.sim_yellow_port, "UDP port", "simulator's yellow robot control");
  cfg.bind("sim_control_port", l.sim_control_port, "UDP port",
           "simulator control: our robots' specs (physics file) go there (sim backend)");
  cfg.bind("robot_specs_period_s", l.robot_specs_period_s, "s",
           "sim backend: our robots' specs are sent at start and this often, so a simulator started "
           "later gets them (0: never)");
  cfg.bind("grsim_address", l.grsim_address, "IPv4", "grSim's address");
  cfg.bind("grsim_port", l.grsim_port, "UDP port", "grSim's legacy command port");
  cfg.bind("bind_address", l.bind_address, "IPv4", "local address the packets leave from (any free port)");
  cfg.bind("serial_device", l.serial_device, "path", "the radio dongle's serial device");
  cfg.bind("serial_baud", l.serial_baud, "baud",
           "the serial line's speed (USB dongles ignore it); a full team at 100 Hz needs about 205 kbaud");
  cfg.bind("serial_retry_s", l.serial_retry_s, "s",
           "a dongle that cannot be opened or went away is tried again after this long");
  cfg.bind("send_on", s.send_on, "-",
           "set: a packet as soon as one world state's commands are all in (the timer only resends "
           "after resend_s); tick: a packet every 1/rate_hz (fixed rate)");
  cfg.bind("set_wait_s", s.set_wait_s, "s",
           "send_on set: a set still incomplete this long after its first command goes out anyway", true);
  cfg.bind("resend_s", s.resend_s, "s",
           "send_on set: nothing sent for this long, the timer sends (stale robots get stops)", true);
  cfg.bind("rate_hz", s.rate_hz, "Hz",
           "the send timer's rate: every packet with send_on tick, the watchdog with send_on set");
  cfg.bind("command_timeout_s", s.command_timeout_s, "s",
           "a robot whose newest command is older than this is sent a stop", true);
  auto& physics = add_physics_param(
      cfg, "commands faster than the robots' top speed (ours.max_speed, plus speed_margin_mps) or "
           "kicking harder than ball.max_speed are dropped; a chip is sent at ours.chip_elevation");
  cfg.bind("speed_margin_mps", s.speed_margin_mps, "m/s",
           "commands up to this much faster than the robots' top speed still pass (a controller may "
           "briefly ask more than a robot can do; the robot clips it)", true);
  cfg.bind("max_angular_radps", s.max_angular_radps, "rad/s",
           "commands turning faster than this are dropped", true);
  cfg.bind("max_dribbler_rpm", s.max_dribbler_rpm, "rpm",
           "dribbler speed sent for dribbler 1.0 (scaled linearly; sim only)", true);
  cfg.bind("charge_kickers", s.charge_kickers, "-",
           "robots with a fresh command may charge their kickers (serial)", true);
  cfg.bind("charge_in_halt", s.charge_in_halt, "-", "and may go on charging during HALT (serial)", true);
  cfg.bind("response_timeout_s", s.response_timeout_s, "s",
           "no reply from the simulator or the robots for this long: degraded (0: never; grsim "
           "sends none)", true);

  return run_service(cfg, argc, argv, [&](Service& svc) {
    route_protobuf_log("radio");
    const Physics phys = load_physics(physics());
    const auto link = radio::open_link(s.link);
    dds::Writer<tiki_msg_RobotFeedback> feedback(svc.participant(), topics::radio_feedback);
    radio::Radio radio(s, phys, *link,
                       {.feedback = [&](const radio::Feedback& f) { feedback.write(radio::to_msg(f)); },
                        .sent = [&](double latency_s) { svc.cycle_done(latency_s); },
                        .health = [&](const std::string& problem) { svc.set_degraded(problem); },
                        .wake_after = [&](double delay_s) {
                          svc.loop().after(delay_s, [&] { radio.on_wake(); });
                        }});

    dds::Reader<tiki_msg_RobotCommand> commands(svc.participant(), topics::control_command);
    dds::Reader<tiki_msg_RefereeState> referee(svc.participant(), topics::game_referee);
    svc.loop().on_data(commands, [&](std::vector<dds::Sample<tiki_msg_RobotCommand>>& samples) {
      for (auto& c : samples) {
        if (c.valid()) radio.on_command(*c);  // an invalid one: a writer went away (staleness stops)
      }
    });
    svc.loop().on_data(referee, [&](std::vector<dds::Sample<tiki_msg_RefereeState>>& samples) {
      for (auto& r : samples) {
        if (r.valid()) radio.on_referee(*r);
      }
    });
    if (link->datagram_fd() >= 0) {
      svc.loop().on_datagram(link->datagram_fd(),
                             [&](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
                               radio.on_datagram(bytes, from);
                             });
    }
    svc.loop().every(radio.period_s(), [&] { radio.tick(); });

    // Our robots' specs to the simulator, so the simulated robots are the ones we plan for.
    UdpSocket control;
    const auto specs = radio::robot_specs_command(phys, radio::our_team(s.link));
    std::optional<std::string> said;  // the simulator's last answer, logged when it changes
    if (radio::link_kind(s.link) == radio::LinkKind::Sim && s.link.robot_specs_period_s > 0) {
      control = UdpSocket::bound(s.link.bind_address, 0);
      const Endpoint to{s.link.sim_address, radio::checked_port(s.link.sim_control_port, "sim_control_port")};
      control.send_to(specs, to);
      svc.loop().every(s.link.robot_specs_period_s, [&, to] { control.send_to(specs, to); });
      svc.loop().on_datagram(control.fd(), [&](std::span<const std::uint8_t> bytes, const sockaddr_in&) {
        const auto errors = radio::robot_specs_reply(bytes);
        const std::string now = !errors ? "no SimulatorResponse"
                                : errors->empty() ? ""
                                                  : fmt::format("{}", fmt::join(*errors, "; "));
        if (now == said) return;
        said = now;
        if (now.empty()) {
          spdlog::info("the simulator took our robots' specs");
        } else {
          spdlog::warn("the simulator answered our robots' specs: {}", now);
        }
      });
    }

    spdlog::info("{}", radio.summary());
    svc.run();
  });
}
