// tiki-gc: the test rig's game controller. Reads the simulator's ground truth (sim/truth), runs the
// match (tiki::gc::Match), sends Referee packets by UDP multicast, asks the simulator to place the
// ball (SimulatorCommand on its control port) and writes the match summary on exit.
#include <spdlog/spdlog.h>

#include <fstream>
#include <string>
#include <vector>

#include "ssl_simulation_control.pb.h"
#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/gc/match.hpp"
#include "tiki/gc/truth.hpp"

namespace {

std::uint16_t port_of(int v, const char* name) {
  if (v <= 0 || v > 65535) throw tiki::ConfigError(std::string(name) + " must be 1..65535");
  return static_cast<std::uint16_t>(v);
}

tiki::gc::Team team_named(const std::string& text, const char* name) {
  if (text == "blue") return tiki::gc::Team::Blue;
  if (text == "yellow") return tiki::gc::Team::Yellow;
  throw tiki::ConfigError(std::string(name) + " must be blue or yellow, not '" + text + "'");
}

template <class Message>
std::vector<std::uint8_t> bytes_of(const Message& m) {
  const std::string s = m.SerializeAsString();
  return {s.begin(), s.end()};
}

}  // namespace

int main(int argc, char** argv) {
  using tiki::gc::Team;
  const tiki::model::Field div_a = tiki::model::Field::division_a();
  const tiki::gc::Settings d;
  tiki::Config cfg("gc", "the test rig's game controller: runs a match from sim/truth");
  // Network (defaults stay on loopback).
  auto& group = cfg.add("group", "224.5.23.1", "IPv4", "multicast group of the Referee packets");
  auto& port = cfg.add("port", 10003, "UDP port", "Referee packets' port");
  auto& interface = cfg.add("interface", "lo", "-", "network interface the packets are sent on");
  auto& rate = cfg.add("rate_hz", 10.0, "Hz", "Referee packets per second (also at once on a change)");
  auto& sim_address = cfg.add("sim_address", "127.0.0.1", "IPv4", "the simulator's control address");
  auto& sim_port = cfg.add("sim_control_port", 10300, "UDP port", "the simulator's control port");
  auto& bind_address = cfg.add("bind_address", "127.0.0.1", "IPv4",
                               "local address of the socket that talks to the simulator");
  auto& truth_timeout = cfg.add("truth_timeout_s", 1.0, "s", "no sim/truth for this long: degraded");
  // The match.
  auto& half = cfg.add("half_s", d.half_s, "s", "length of each half");
  auto& half_time = cfg.add("half_time_s", d.half_time_s, "s", "break between the halves");
  auto& halt = cfg.add("halt_s", d.halt_s, "s", "HALT before each half's first STOP");
  auto& stop = cfg.add("stop_s", d.stop_s, "s", "STOP before each kickoff or free kick");
  auto& kickoff_delay = cfg.add("kickoff_delay_s", d.kickoff_delay_s, "s",
                                "from PREPARE_KICKOFF to NORMAL_START");
  auto& first_kickoff = cfg.add("first_kickoff", "blue", "-", "team kicking off the first half");
  auto& blue_positive = cfg.add("blue_on_positive_half", d.blue_on_positive_half, "-",
                                "blue defends the +x half in the first half (sides swap at half time)");
  auto& blue_name = cfg.add("blue_name", d.blue_name, "-", "blue team's name");
  auto& yellow_name = cfg.add("yellow_name", d.yellow_name, "-", "yellow team's name");
  auto& blue_keeper = cfg.add("blue_goalkeeper", d.blue_goalkeeper, "id", "blue goalkeeper's robot id");
  auto& yellow_keeper = cfg.add("yellow_goalkeeper", d.yellow_goalkeeper, "id",
                                "yellow goalkeeper's robot id");
  auto& max_bots = cfg.add("max_allowed_bots", d.max_allowed_bots, "-", "robots allowed per team");
  auto& timeouts = cfg.add("timeouts", d.timeouts, "-", "timeouts per team");
  auto& timeout_time = cfg.add("timeout_time_s", d.timeout_time_s, "s", "timeout time per team");
  // The field and the rules.
  auto& length = cfg.add("field_length_m", div_a.length, "m", "goal line to goal line");
  auto& width = cfg.add("field_width_m", div_a.width, "m", "touch line to touch line");
  auto& goal_width = cfg.add("goal_width_m", div_a.goal_width, "m", "between the goal posts");
  auto& goal_height = cfg.add("goal_height_m", d.goal_height, "m", "a ball above this misses the goal");
  auto& physics = cfg.add("physics", tiki::default_physics_path(), "path",
                          "the shared physics parameters (the ball's radius)");
  auto& offset = cfg.add("placement_offset_m", d.placement_offset, "m",
                         "a ball out is placed this far inside the lines");
  auto& tolerance = cfg.add("placement_tolerance_m", d.placement_tolerance, "m",
                            "a ball farther from its spot at the restart is teleported again");
  auto& retry = cfg.add("placement_retry_s", d.placement_retry_s, "s", "wait after a repeated teleport");
  auto& attempts = cfg.add("placement_attempts", d.placement_attempts, "-",
                           "repeated teleports before the restart goes ahead anyway");
  auto& stop_speed = cfg.add("stop_speed_max_mps", d.stop_speed_max, "m/s", "robot speed limit in STOP");
  auto& grace = cfg.add("stop_grace_s", d.stop_grace_s, "s", "time to slow down after STOP");
  auto& kick_speed = cfg.add("kick_speed_max_mps", d.kick_speed_max, "m/s", "ball speed limit");
  // The run.
  auto& duration = cfg.add("duration", 0.0, "s", "stop after this long; 0: run until SIGINT/SIGTERM");
  auto& summary_path = cfg.add("summary", "", "path", "write the match summary (JSON) here on exit");

  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::gc::Settings s;
    s.field.length = length();
    s.field.width = width();
    s.field.goal_width = goal_width();
    s.goal_height = goal_height();
    s.ball_radius = tiki::load_physics(physics()).ball.radius;
    s.half_s = half();
    s.half_time_s = half_time();
    s.halt_s = halt();
    s.stop_s = stop();
    s.kickoff_delay_s = kickoff_delay();
    s.first_kickoff = team_named(first_kickoff(), "first_kickoff");
    s.blue_on_positive_half = blue_positive();
    s.blue_name = blue_name();
    s.yellow_name = yellow_name();
    s.blue_goalkeeper = blue_keeper();
    s.yellow_goalkeeper = yellow_keeper();
    s.max_allowed_bots = max_bots();
    s.timeouts = timeouts();
    s.timeout_time_s = timeout_time();
    s.placement_offset = offset();
    s.placement_tolerance = tolerance();
    s.placement_retry_s = retry();
    s.placement_attempts = attempts();
    s.stop_speed_max = stop_speed();
    s.stop_grace_s = grace();
    s.kick_speed_max = kick_speed();
    if (!(rate() > 0) || duration() < 0 || !(truth_timeout() > 0)) {
      throw tiki::ConfigError("rate_hz and truth_timeout_s must be > 0, duration >= 0");
    }
    const tiki::Endpoint referee_to{group(), port_of(port(), "port")};
    const tiki::Endpoint sim_to{sim_address(), port_of(sim_port(), "sim_control_port")};

    tiki::gc::Match match(s, tiki::now_s());
    tiki::dds::Reader<tiki_msg_SimTruth> truth(svc.participant(), tiki::topics::sim_truth);
    auto referee_socket = tiki::UdpSocket::multicast_sender(interface());
    auto control = tiki::UdpSocket::bound(bind_address(), 0);
    tiki::BadInput bad_truth("gc sim/truth");
    tiki::BadInput bad_control("gc simulator " + sim_to.str());
    spdlog::info("Referee packets to {} via {} at {} Hz; simulator control at {}; halves of {} s",
                 referee_to.str(), interface(), rate(), sim_to.str(), half());

    auto send_packet = [&] {
      const auto bytes = bytes_of(match.referee(tiki::now_s()));
      referee_socket.send_to(bytes, referee_to);
      svc.cycle_done();
    };
    std::uint64_t teleports_sent = 0, answers = 0;
    double unanswered_since = -1;  // steady s of the oldest unanswered request
    bool warned_silent = false;
    // After every input: the teleports the match asked for, and a packet at once on a change.
    auto flush = [&] {
      for (const auto& tp : match.take_teleports()) {
        tiki::ssl::SimulatorCommand cmd;
        auto* b = cmd.mutable_control()->mutable_teleport_ball();
        b->set_x(static_cast<float>(tp.pos.x));
        b->set_y(static_cast<float>(tp.pos.y));
        b->set_z(0.0F);
        b->set_vx(0.0F);
        b->set_vy(0.0F);
        b->set_vz(0.0F);
        control.send_to(bytes_of(cmd), sim_to);
        ++teleports_sent;
        if (unanswered_since < 0) unanswered_since = tiki::steady_s();
        spdlog::debug("teleport ball to ({:.2f}, {:.2f})", tp.pos.x, tp.pos.y);
      }
      if (match.take_changed()) send_packet();
    };

    double last_truth = -1;  // steady s
    std::string why;
    svc.loop().on_data(truth, [&](std::vector<tiki::dds::Sample<tiki_msg_SimTruth>>& samples) {
      for (auto& sample : samples) {
        if (!sample.valid()) continue;
        auto t = tiki::gc::truth_from(*sample, &why);
        if (!t) {
          bad_truth.drop("non-finite truth", why);
          continue;
        }
        match.on_truth(*t, tiki::now_s());
        last_truth = tiki::steady_s();
      }
      flush();
    });
    svc.loop().on_datagram(control.fd(), [&](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
      tiki::ssl::SimulatorResponse r;
      if (!r.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
        bad_control.drop("unparsable response", std::to_string(bytes.size()) + " bytes from " +
                                                    tiki::Endpoint::from(from).str());
        return;
      }
      ++answers;
      unanswered_since = answers >= teleports_sent ? -1 : tiki::steady_s();
      if (warned_silent) spdlog::info("simulator control answers again");
      warned_silent = false;
      for (const auto& e : r.errors()) {
        spdlog::warn("simulator refused a teleport: {} {}", e.code(), e.message());
      }
    });
    // The match's timed steps run at 100 Hz whether truth comes or not.
    svc.loop().every(0.01, [&] {
      match.update(tiki::now_s());
      flush();
    });
    svc.loop().every(1.0 / rate(), send_packet);
    svc.loop().every(1.0, [&] {
      const double now = tiki::steady_s();
      if (last_truth < 0 || now - last_truth > truth_timeout()) svc.set_degraded("no sim/truth");
      else svc.set_degraded("");
      if (!warned_silent && unanswered_since >= 0 && now - unanswered_since > 1.0) {
        spdlog::warn("simulator control at {}: no answer to {} of {} teleports", sim_to.str(),
                     teleports_sent - answers, teleports_sent);
        warned_silent = true;
      }
    });
    if (duration() > 0) {
      svc.loop().after(duration(), [&] {
        spdlog::info("--duration {} s reached: stopping", duration());
        svc.loop().stop();
      });
    }
    svc.run();

    const double t_end = tiki::now_s();
    const auto summary = match.summary(t_end);
    std::string written = "not written (no --summary)";
    if (!summary_path().empty()) {
      std::ofstream out(summary_path());
      out << summary.dump(2) << "\n";
      written = out ? "written to " + summary_path() : "NOT written: cannot write " + summary_path();
    }
    spdlog::info("match summary: blue {} : {} yellow, {} kicks, {} passes, possession blue {:.0f}%, "
                 "{:.1f} s, {}; {}",
                 summary["score"]["blue"].get<int>(), summary["score"]["yellow"].get<int>(),
                 summary["kicks"].get<int>(), summary["passes"].get<int>(),
                 summary["possession"]["blue"].get<double>() * 100.0,
                 summary["run_time_s"].get<double>(), summary["stage"].get<std::string>(), written);
  });
}
