// tiki-sim: stands in for the field. Moves robots from SSL simulation-protocol commands (UDP
// control/blue/yellow ports) and sends SSL-Vision wrapper packets of the scene by multicast, as
// grSim and the ER-Force simulator do. Its only DDS traffic is system/status.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/sim/protocol.hpp"
#include "tiki/sim/truth.hpp"
#include "tiki/sim/vision.hpp"
#include "tiki/sim/world.hpp"

namespace {

std::uint16_t port_of(int value, const char* name) {
  if (value < 1 || value > 65535)
    throw std::invalid_argument(std::string(name) + " must be 1..65535");
  return static_cast<std::uint16_t>(value);
}

template <class Message>
std::vector<std::uint8_t> encode(const Message& m) {
  std::vector<std::uint8_t> bytes(m.ByteSizeLong());
  m.SerializeToArray(bytes.data(), static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tiki;
  Config cfg("sim", "field simulator: SSL simulation protocol in, SSL-Vision packets out");
  const sim::SimRobotParams rp;
  const sim::SimBallParams bp;
  const sim::VisionConfig vc;

  auto& division = cfg.add("division", "A", "-", "field size: A (12 x 9 m) or B (9 x 6 m)");
  auto& robots_per_team =
      cfg.add("robots_per_team", 6, "-", "robots of each team at the start (0..16)");
  auto& blue_positive = cfg.add("blue_on_positive_half", false, "-",
                                "blue starts on (and defends) the +x half; false: the -x half");
  auto& step_hz = cfg.add("step_hz", 200.0, "Hz", "physics steps per simulated second");
  auto& speed0 = cfg.add("simulation_speed", 1.0, "-",
                         "simulated seconds per real second at the start (0 pauses; the control "
                         "port can change it)");
  auto& physics = cfg.add("physics", default_physics_path(), "path",
                          "the shared physics parameters: the ball, and the 'ours' robot class for "
                          "every robot of both teams");

  // Only what the shared physics file does not hold: turning, the kicker, the front, the walls.
  auto& robot_wacc = cfg.add("robot_angular_acc_radps2", rp.angular_acc_max, "rad/s^2",
                             "robot angular acceleration limit");
  auto& robot_wmax = cfg.add("robot_angular_speed_max_radps", rp.angular_speed_max, "rad/s",
                             "robot angular speed limit");
  auto& kick_max = cfg.add("kick_speed_max_mps", rp.kick_speed_max, "m/s",
                           "kick speeds are clamped here; 0: the physics file's ball max_speed "
                           "(the rules' limit)");
  auto& front_angle =
      cfg.add("robot_front_half_angle_rad", rp.front_half_angle, "rad",
              "half the angle of the robot's front (dribbler, kicker) seen from its centre");
  auto& ball_wall = cfg.add("ball_wall_restitution", bp.wall_restitution, "-",
                            "share of its speed towards a wall the ball keeps after bouncing "
                            "(also off a goal's posts and outside)");
  const sim::GoalParams gp;
  auto& goal_restitution =
      cfg.add("goal_restitution", bp.goal_restitution, "-",
              "share of its speed towards a goal's inside wall the ball keeps (the goal's "
              "damping material): a ball shot in stays in");
  auto& goal_friction =
      cfg.add("goal_friction", bp.goal_friction, "-",
              "share of its speed along a goal's inside wall the ball loses there (0..1)");
  auto& goal_thickness = cfg.add("goal_wall_thickness_m", gp.wall_thickness, "m",
                                 "thickness of the goals' back and side walls (and posts)");
  auto& goal_height = cfg.add("goal_height_m", gp.height, "m",
                              "height of the goals' walls: a ball above it flies over");
  auto& command_latency = cfg.add("command_latency_s", 0.0, "s",
                                  "robot command latency: a command takes effect this long "
                                  "(simulated time) after it arrived");

  auto& cameras = cfg.add("camera_count", vc.camera_count, "-",
                          "cameras (1..8; 4: quadrants in grSim's numbering)");
  auto& overlap = cfg.add("camera_overlap_m", vc.overlap, "m",
                          "width of the band around a split line that both cameras see");
  auto& camera_height =
      cfg.add("camera_height_m", vc.camera_height, "m", "camera height above the field");
  auto& vision_hz =
      cfg.add("vision_rate_hz", 60.0, "Hz", "frames per simulated second, each camera");
  auto& geometry_period = cfg.add("geometry_period_s", vc.geometry_period, "s",
                                  "simulated time between geometry packets");
  auto& pos_noise = cfg.add("vision_position_noise_m", vc.position_noise, "m",
                            "standard deviation of Gaussian noise on detected positions", true);
  auto& ori_noise =
      cfg.add("vision_orientation_noise_rad", vc.orientation_noise, "rad",
              "standard deviation of Gaussian noise on detected robot headings", true);
  auto& vision_latency = cfg.add("vision_latency_s", vc.latency, "s",
                                 "vision latency: packets leave this long (simulated time) after "
                                 "their capture time; t_sent says so, t_capture stays the capture");
  auto& missed = cfg.add("vision_missed_detection", vc.missed_detection, "-",
                         "probability (0..1) that an object is missing from one camera's frame, "
                         "drawn per object and camera",
                         true);
  auto& seed = cfg.add("seed", 1, "-",
                       "noise and missed-detection generator seed (same seed, same frames)");
  auto& truth_hz = cfg.add("truth_rate_hz", 100.0, "Hz",
                           "how often the ground truth goes out on sim/truth (simulated time)");

  auto& bind_address = cfg.add("bind_address", "127.0.0.1", "IPv4",
                               "address the simulation-protocol ports listen on");
  auto& control_port = cfg.add("control_port", 10300, "-", "simulator control (SimulatorCommand)");
  auto& blue_port = cfg.add("blue_port", 10301, "-", "blue robot control (RobotControl)");
  auto& yellow_port = cfg.add("yellow_port", 10302, "-", "yellow robot control (RobotControl)");
  auto& grsim_port =
      cfg.add("grsim_port", 20011, "-", "grSim's legacy commands and replacement (grSim_Packet)");
  auto& vision_address = cfg.add("vision_address", "224.5.23.2", "IPv4", "vision multicast group");
  auto& vision_port = cfg.add("vision_port", 10020, "-", "vision multicast port");
  auto& vision_interface = cfg.add("vision_interface", "lo", "-", "interface vision is sent on");

  return run_service(cfg, argc, argv, [&](Service& svc) {
    sim::Division div = sim::Division::A;
    if (division() == "A" || division() == "a")
      div = sim::Division::A;
    else if (division() == "B" || division() == "b")
      div = sim::Division::B;
    else
      throw std::invalid_argument("division must be A or B, not '" + division() + "'");
    const Physics phys = load_physics(physics());
    sim::WorldConfig wc = sim::WorldConfig::division(div);
    wc.robot = phys.ours;
    wc.ball = phys.ball;
    wc.robots_per_team = robots_per_team();
    wc.blue_on_positive_half = blue_positive();
    wc.step_hz = step_hz();
    wc.robot_sim.angular_acc_max = robot_wacc();
    wc.robot_sim.angular_speed_max = robot_wmax();
    wc.robot_sim.kick_speed_max = kick_max();
    wc.robot_sim.front_half_angle = front_angle();
    wc.ball_sim.wall_restitution = ball_wall();
    wc.ball_sim.goal_restitution = goal_restitution();
    wc.ball_sim.goal_friction = goal_friction();
    wc.goal.wall_thickness = goal_thickness();
    wc.goal.height = goal_height();
    wc.command_latency = command_latency();
    if (!(vision_hz() > 0)) throw std::invalid_argument("vision_rate_hz must be positive");
    if (!(speed0() >= 0 && speed0() <= sim::kMaxSimulationSpeed)) {
      throw std::invalid_argument("simulation_speed must be 0..100");
    }

    sim::VisionConfig vcfg;
    vcfg.camera_count = cameras();
    vcfg.overlap = overlap();
    vcfg.camera_height = camera_height();
    vcfg.geometry_period = geometry_period();
    vcfg.position_noise = pos_noise();
    vcfg.orientation_noise = ori_noise();
    vcfg.latency = vision_latency();
    vcfg.missed_detection = missed();
    vcfg.seed = static_cast<std::uint64_t>(seed());

    sim::World world(wc);
    sim::VisionBuilder vision(wc, vcfg);
    sim::VisionDelay vision_delay(vcfg.latency);
    BadInput bad("sim");
    sim::Protocol protocol(world, bad);
    protocol.set_simulation_speed(speed0());
    cfg.on_change("vision_position_noise_m", [&] { vision.set_noise(pos_noise(), ori_noise()); });
    cfg.on_change("vision_orientation_noise_rad",
                  [&] { vision.set_noise(pos_noise(), ori_noise()); });
    cfg.on_change("vision_missed_detection", [&] {
      try {
        vision.set_missed_detection(missed());
      } catch (const std::invalid_argument& e) {
        spdlog::warn("vision_missed_detection {} refused: {}", missed(), e.what());
      }
    });

    UdpSocket control = UdpSocket::bound(bind_address(), port_of(control_port(), "control_port"));
    UdpSocket blue = UdpSocket::bound(bind_address(), port_of(blue_port(), "blue_port"));
    UdpSocket yellow = UdpSocket::bound(bind_address(), port_of(yellow_port(), "yellow_port"));
    UdpSocket grsim = UdpSocket::bound(bind_address(), port_of(grsim_port(), "grsim_port"));
    UdpSocket vision_out = UdpSocket::multicast_sender(vision_interface());
    const sockaddr_in vision_to =
        Endpoint{vision_address(), port_of(vision_port(), "vision_port")}.sockaddr();

    // One log line per new peer on a port, never per packet.
    std::map<std::string, std::set<std::string>> peers;
    auto note_peer = [&peers](const char* port, const sockaddr_in& from) {
      const std::string who = Endpoint::from(from).str();
      if (peers[port].insert(who).second) spdlog::info("{} packets from {}", port, who);
    };
    svc.loop().on_datagram(control.fd(),
                           [&](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
                             note_peer("simulator control", from);
                             control.send_to(encode(protocol.simulator_command(bytes)), from);
                           });
    auto team_port = [&](sim::Team team, UdpSocket& sock) {
      svc.loop().on_datagram(sock.fd(), [&, team](std::span<const std::uint8_t> bytes,
                                                  const sockaddr_in& from) {
        note_peer(team == sim::Team::Blue ? "blue robot control" : "yellow robot control", from);
        sock.send_to(encode(protocol.robot_control(team, bytes)), from);
      });
    };
    svc.loop().on_datagram(grsim.fd(),
                           [&](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
                             note_peer("grSim commands", from);
                             protocol.grsim_packet(bytes);
                           });
    team_port(sim::Team::Blue, blue);
    team_port(sim::Team::Yellow, yellow);

    const double vision_period = 1.0 / vision_hz();
    double next_vision = 0.0;  // simulation time of the next frame
    bool send_failing = false;
    // Frames wait in vision_delay for the vision latency; sent once due.
    auto send_vision = [&] {
      for (const auto& packet : vision_delay.due(world.time())) {
        const bool ok = vision_out.send_to(encode(packet), vision_to);
        if (ok == send_failing) {
          if (ok)
            spdlog::info("vision packets go out again");
          else
            spdlog::warn("cannot send vision to {}:{} on {}", vision_address(), vision_port(),
                         vision_interface());
          send_failing = !ok;
        }
      }
    };

    // Fixed physics steps, as many as the simulated time owed since the last tick; a tick that
    // cannot catch up within its time slice drops the rest (and says so in the status).
    double owed = 0.0;
    double last = steady_s();
    const double tick = 1.0 / wc.step_hz;
    tiki::dds::Writer<tiki_msg_SimTruth> truth(svc.participant(), tiki::topics::sim_truth);
    double next_truth = 0.0;
    const double truth_period = 1.0 / std::max(1.0, truth_hz());
    svc.loop().every(tick, [&] {
      const double now = steady_s();
      owed += (now - last) * protocol.simulation_speed();
      last = now;
      const double deadline = now + 0.05;
      while (owed >= world.dt()) {
        world.step();
        owed -= world.dt();
        if (world.time() + 1e-9 >= next_vision) {
          vision_delay.push(world.time(), vision.frame(world));
          next_vision += vision_period;
          if (next_vision < world.time()) next_vision = world.time() + vision_period;
        }
        send_vision();
        if (world.time() + 1e-9 >= next_truth) {
          truth.write(*tiki::sim::ground_truth(world, tiki::now_s()));
          next_truth = world.time() + truth_period;
        }
        if (steady_s() > deadline) break;
      }
      if (owed >= world.dt()) {
        svc.set_degraded(fmt::format("cannot keep up with simulation speed {:g}",
                                     protocol.simulation_speed()));
        owed = 0.0;
      } else {
        svc.set_degraded("");
      }
      svc.cycle_done();
    });

    spdlog::info(
        "division {} field, {} robots a team, {} Hz steps, physics {}; control {}:{}, blue {}, "
        "yellow {}, grSim {}; vision {}:{} on {} at {} Hz from {} cameras, latency {} s, "
        "missed {}; command latency {} s",
        division(), wc.robots_per_team, wc.step_hz, physics(), bind_address(), control_port(),
        blue_port(), yellow_port(), grsim_port(), vision_address(), vision_port(),
        vision_interface(), vision_hz(), vision.cameras().size(), vcfg.latency,
        vcfg.missed_detection, wc.command_latency);
    svc.run();
    spdlog::info("simulated {:.1f} s in {} steps, {} kicks, {} bad inputs", world.time(),
                 world.steps(), world.kicks(), bad.total());
  });
}
