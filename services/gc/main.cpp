// tiki-gc: the test rig's game controller. Reads the simulator's ground truth (sim/truth) or the
// cameras (SSL-Vision packets, any simulator's or a field's: --truth_source=vision), runs the match, sends Referee packets by UDP multicast, asks the simulator to place the ball
// (SimulatorCommand on its control port) and writes the match summary on exit. The logic is
// tiki::gc::GameController; this file declares the parameters and wires it to DDS and the sockets.
#include <spdlog/spdlog.h>

#include <optional>
#include <string>

#include "tiki/common/physics.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/gc/game_controller.hpp"

int main(int argc, char** argv) {
  using namespace tiki;
  Config cfg("gc", "the test rig's game controller: runs a match from sim/truth or the cameras");
  gc::NetworkSettings net;
  gc::ControllerSettings s;
  gc::Settings& m = s.match;
  // Network (defaults stay on loopback).
  cfg.bind("group", net.group, "IPv4", "multicast group of the Referee packets");
  cfg.bind("port", net.port, "UDP port", "Referee packets' port");
  cfg.bind("interface", net.interface, "-", "network interface the packets are sent on");
  cfg.bind("rate_hz", s.rate_hz, "Hz", "Referee packets per second (also at once on a change)");
  cfg.bind("sim_address", net.sim_address, "IPv4", "the simulator's control address");
  cfg.bind("sim_control_port", net.sim_control_port, "UDP port", "the simulator's control port");
  cfg.bind("bind_address", net.bind_address, "IPv4",
           "local address of the socket that talks to the simulator");
  cfg.bind("truth_source", s.truth_source, "-",
           "what the referee watches: sim (tiki-sim's sim/truth) or vision (the cameras' SSL-Vision packets, "
           "filtered as tiki's world model does: any simulator that speaks the league's protocols, or a field)");
  cfg.bind("vision_group", net.vision_group, "IPv4", "multicast group of the SSL-Vision packets (truth_source vision)");
  cfg.bind("vision_port", net.vision_port, "UDP port", "SSL-Vision packets' port (truth_source vision)");
  cfg.bind("vision_interface", net.vision_interface, "-", "network interface the SSL-Vision packets arrive on");
  cfg.bind("truth_timeout_s", s.truth_timeout_s, "s", "no truth (sim/truth, or vision frames) for this long: degraded");
  // The match.
  cfg.bind("half_s", m.half_s, "s", "length of each half");
  cfg.bind("half_time_s", m.half_time_s, "s", "break between the halves");
  cfg.bind("halt_s", m.halt_s, "s", "HALT before each half's first STOP");
  cfg.bind("stop_s", m.stop_s, "s", "STOP before each kickoff or free kick");
  cfg.bind("kickoff_delay_s", m.kickoff_delay_s, "s",
           "PREPARE_* at least (and STOP after a placement) before the game goes on");
  cfg.bind("prepare_timeout_s", m.prepare_timeout_s, "s",
           "PREPARE_* at most: NORMAL_START even when the robots are not in position");
  cfg.bind("free_kick_time_s", m.free_kick_time_s, "s",
           "a kickoff or free kick not in play after this: FORCE_START");
  cfg.bind("no_progress_s", m.no_progress_s, "s", "the ball at rest in play this long: FORCE_START");
  cfg.bind("penalty_time_s", m.penalty_time_s, "s", "a penalty not scored in this time failed");
  cfg.bind("placement_time_s", m.placement_time_s, "s", "a team's time to place the ball");
  cfg.bind("blue_can_place", m.blue_can_place, "-", "blue places the ball itself (else the rig does)");
  cfg.bind("yellow_can_place", m.yellow_can_place, "-", "yellow places the ball itself (else the rig does)");
  cfg.bind("first_kickoff", s.first_kickoff, "-", "team kicking off the first half");
  cfg.bind("blue_on_positive_half", m.blue_on_positive_half, "-",
           "blue defends the +x half in the first half (sides swap at half time)");
  cfg.bind("blue_name", m.blue_name, "-", "blue team's name");
  cfg.bind("yellow_name", m.yellow_name, "-", "yellow team's name");
  cfg.bind("blue_goalkeeper", m.blue_goalkeeper, "id", "blue goalkeeper's robot id");
  cfg.bind("yellow_goalkeeper", m.yellow_goalkeeper, "id", "yellow goalkeeper's robot id");
  cfg.bind("max_allowed_bots", m.max_allowed_bots, "-", "robots allowed per team");
  cfg.bind("timeouts", m.timeouts, "-", "timeouts per team");
  cfg.bind("timeout_time_s", m.timeout_time_s, "s", "timeout time per team");
  cfg.bind("timeout_length_s", m.timeout_length_s, "s", "how long a team's timeout lasts (at most its time left)");
  cfg.bind("timeout_requests", s.timeout_requests, "team:s,...",
           "timeouts the teams ask for, by the match's clock (e.g. blue:60,yellow:200); empty: none");
  // The field and the rules.
  cfg.bind("field_length_m", m.field.length, "m", "goal line to goal line");
  cfg.bind("field_width_m", m.field.width, "m", "touch line to touch line");
  cfg.bind("goal_width_m", m.field.goal_width, "m", "between the goal posts");
  cfg.bind("goal_height_m", m.goal_height, "m", "a ball above this misses the goal");
  auto& physics = add_physics_param(cfg, "the ball and our robots (fouls, the possession times)");
  cfg.bind("placement_tolerance_m", m.placement_tolerance, "m",
           "a placed ball lies within this of its spot (else placed or teleported again)");
  cfg.bind("placement_retry_s", m.placement_retry_s, "s", "wait after a repeated teleport");
  cfg.bind("placement_attempts", m.placement_attempts, "-",
           "repeated teleports before the restart goes ahead anyway");
  cfg.bind("stop_speed_max_mps", m.stop_speed_max, "m/s", "robot speed limit in STOP");
  cfg.bind("kick_speed_max_mps", m.kick_speed_max, "m/s", "ball speed limit");
  // The run.
  cfg.bind("duration", s.duration_s, "s", "stop after this long; 0: run until SIGINT/SIGTERM");
  cfg.bind("end_with_match", s.end_with_match, "-", "exit (code 0) once the match is over (POST_GAME)");
  cfg.bind("summary", s.summary_path, "path", "write the match summary (JSON) here on exit");

  return run_service(cfg, argc, argv, [&](Service& svc) {
    route_protobuf_log("gc");  // the simulator's replies
    const Endpoint referee_to = net.referee_to();
    const Endpoint sim_to = net.sim_to();
    auto referee_socket = UdpSocket::multicast_sender(net.interface);
    auto control = UdpSocket::bound(net.bind_address, 0);
    gc::GameController gc(s, load_physics(physics()), sim_to.str(),
                          {.referee = [&](std::span<const std::uint8_t> bytes) {
                             referee_socket.send_to(bytes, referee_to);
                             svc.cycle_done();
                           },
                           .simulator = [&](std::span<const std::uint8_t> bytes) {
                             control.send_to(bytes, sim_to);
                           }});
    std::optional<UdpSocket> cameras;
    if (gc.from_vision()) {
      cameras = UdpSocket::multicast_receiver(net.vision_group, net.vision_from().port, net.vision_interface);
      svc.loop().on_datagram(cameras->fd(), [&](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
        gc.on_vision(bytes, now_s(), Endpoint::from(from).str());
      });
    }
    dds::Reader<tiki_msg_SimTruth> truth(svc.participant(), topics::sim_truth);
    svc.loop().on_data(truth, [&](std::vector<dds::Sample<tiki_msg_SimTruth>>& samples) {
      for (auto& sample : samples) {
        if (sample.valid()) gc.on_truth(*sample);
      }
    });
    svc.loop().on_datagram(control.fd(), [&](std::span<const std::uint8_t> bytes,
                                             const sockaddr_in& from) {
      gc.on_sim_response(bytes, from);
    });
    svc.loop().every(gc::GameController::kUpdatePeriodS, [&] { gc.update(); });
    svc.loop().every(1.0 / s.rate_hz, [&] { gc.send_referee(); });
    svc.loop().every(gc::GameController::kHealthPeriodS, [&] { svc.set_degraded(gc.check_health()); });
    if (s.end_with_match) {
      svc.loop().every(gc::GameController::kHealthPeriodS, [&] {
        if (gc.match().stage() != ssl::Referee::POST_GAME) return;
        spdlog::info("the match is over: stopping");
        svc.loop().stop();
      });
    }
    if (s.duration_s > 0) {
      svc.loop().after(s.duration_s, [&] {
        spdlog::info("--duration {} s reached: stopping", s.duration_s);
        svc.loop().stop();
      });
    }
    spdlog::info("Referee packets to {} via {} at {} Hz; simulator control at {}; halves of {} s; watching {}",
                 referee_to.str(), net.interface, s.rate_hz, sim_to.str(), m.half_s,
                 gc.from_vision() ? "the cameras at " + net.vision_from().str() + " on " + net.vision_interface
                                  : std::string("sim/truth"));
    svc.run();
    gc.finish();
  });
}
