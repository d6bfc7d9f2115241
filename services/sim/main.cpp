// tiki-sim: stands in for the field. Moves robots from SSL simulation-protocol commands (UDP
// control/blue/yellow ports) and sends SSL-Vision wrapper packets of the scene by multicast, as
// grSim and the ER-Force simulator do; the ground truth goes out on sim/truth. The logic is
// tiki::sim::Simulation; this file declares the parameters and wires it to the sockets and DDS.
#include <spdlog/spdlog.h>

#include <string>

#include "tiki/common/physics.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/proto/bytes.hpp"
#include "tiki/sim/simulation.hpp"
#include "tiki/sim/truth.hpp"

int main(int argc, char** argv) {
  using namespace tiki;
  Config cfg("sim", "field simulator: SSL simulation protocol in, SSL-Vision packets out");
  sim::Settings s;
  sim::WorldConfig& w = s.world;
  sim::VisionConfig& v = s.vision;
  sim::NetworkSettings net;

  cfg.bind("division", s.division, "-", "field size: A (12 x 9 m) or B (9 x 6 m)");
  cfg.bind("robots_per_team", w.robots_per_team, "-",
           "robots of each team at the start (0.." + std::to_string(model::kMaxRobotsPerTeam) +
               "), ids 0..N-1");
  cfg.bind("blue_on_positive_half", w.blue_on_positive_half, "-",
           "blue starts on (and defends) the +x half; false: the -x half");
  cfg.bind("step_hz", w.step_hz, "Hz", "physics steps per simulated second");
  cfg.bind("simulation_speed", s.simulation_speed, "-",
           "simulated seconds per real second at the start (0 pauses; the control port can change it)");
  auto& physics = add_physics_param(cfg, "the ball, and the 'ours' robot class for every robot of both teams "
                                         "(its spec: body, limits, dribbler bar, kicker) until a team sends its own");

  // The simulator's own physics, beyond the shared file's sizes and limits: the robots' bodies
  // and motors, the ball's material, the contacts. The shared file's ball decelerations are what
  // the vision geometry reports (nominal, as real vision does), not what moves the ball.
  sim::SimRobotParams& rs = w.robot_sim;
  sim::SimBallParams& bs = w.ball_sim;
  cfg.bind("robot_mass_kg", rs.mass, "kg", "robot mass");
  cfg.bind("robot_inertia_kgm2", rs.inertia, "kg m^2", "robot moment of inertia about its vertical axis");
  cfg.bind("robot_drive_force_n", rs.drive_force, "N",
           "most the wheels push the body with while speeding up (acceleration = force / mass)");
  cfg.bind("robot_brake_force_n", rs.brake_force, "N", "most the wheels push with while slowing down");
  cfg.bind("robot_drive_torque_nm", rs.drive_torque, "N m",
           "most the wheels turn the body with (angular acceleration = torque / inertia)");
  cfg.bind("robot_angular_speed_max_radps", rs.angular_speed_max, "rad/s",
           "robot angular speed limit");
  cfg.bind("robot_restitution", rs.restitution, "-",
           "share of its closing speed a robot gives back hitting a robot or a wall");
  cfg.bind("kick_spin", rs.kick_spin, "-",
           "spin a kick gives the ball, as a share of the rolling spin at its speed (0: none, "
           "negative: back spin)");
  cfg.bind("robot_front_half_angle_rad", rs.front_half_angle, "rad",
           "half the angle of the robot's flat hull front seen from its centre; the front stands at "
           "radius * cos(angle) from the centre; a dribbler bar nearer the centre (the robot spec's "
           "center_to_dribbler) sits in a mouth as wide as the bar");
  cfg.bind("robot_front_contact_margin_m", rs.contact_margin, "m",
           "gap up to which the ball counts as touching the dribbler bar (the kicker and dribbler reach it)");
  cfg.bind("robot_front_restitution", rs.front_restitution, "-",
           "share of its closing speed the ball keeps bouncing off the front (damped)");
  cfg.bind("dribbler_catch_speed_mps", rs.dribbler_catch_speed, "m/s",
           "a ball touching the front faster than this relative to it bounces instead of being held");
  cfg.bind("dribbler_max_acc_mps2", rs.dribbler_max_acc, "m/s^2",
           "a held ball slips away from the dribbler when the robot pulls it harder than this");
  cfg.bind("ball_mass_kg", bs.mass, "kg", "ball mass (a golf ball)");
  cfg.bind("ball_inertia_factor", bs.inertia_factor, "-",
           "ball moment of inertia over mass * radius^2 (0.4: a solid sphere)");
  cfg.bind("ball_sliding_friction", bs.sliding_friction, "-",
           "Coulomb friction coefficient between ball and carpet while the contact point slips");
  cfg.bind("ball_rolling_resistance", bs.rolling_resistance, "-",
           "rolling resistance coefficient: a rolling ball decelerates by this times g");
  cfg.bind("ball_ground_restitution", bs.ground_restitution, "-",
           "share of its vertical speed a landing ball keeps");
  cfg.bind("ball_min_hop_speed_mps", bs.min_hop_speed, "m/s",
           "a ball bouncing up slower than this stays on the ground");
  cfg.bind("ball_robot_restitution", bs.robot_restitution, "-",
           "share of its closing speed the ball keeps bouncing off a robot's round body");
  cfg.bind("ball_wall_restitution", bs.wall_restitution, "-",
           "share of its speed towards a wall the ball keeps after bouncing (also off a goal's "
           "posts and outside)");
  cfg.bind("bounce_min_speed_mps", w.bounce_min_speed, "m/s",
           "contacts closing slower than this do not bounce (a body pressed on another rests on it)");
  cfg.bind("goal_restitution", bs.goal_restitution, "-",
           "share of its speed towards a goal's inside wall the ball keeps (the goal's damping "
           "material): a ball shot in stays in");
  cfg.bind("goal_friction", bs.goal_friction, "-",
           "share of its speed along a goal's inside wall the ball loses there (0..1)");
  cfg.bind("goal_wall_thickness_m", w.goal.wall_thickness, "m",
           "thickness of the goals' back and side walls (and posts)");
  cfg.bind("goal_height_m", w.goal.height, "m", "height of the goals' walls: a ball above it flies over");
  cfg.bind("command_latency_s", w.command_latency, "s",
           "robot command latency: a command takes effect this long (simulated time) after it arrived");
  w.command_timeout = 0.1;  // what tiki's firmware does (firmware/core: RobotConfig::command_timeout_s)
  cfg.bind("command_timeout_s", w.command_timeout, "s",
           "a robot told nothing for this long (simulated time) stops, as its firmware would (0: it "
           "keeps its last command for ever, as grSim does)");

  cfg.bind("camera_count", v.camera_count, "-", "cameras (1..8; 4: quadrants in grSim's numbering)");
  cfg.bind("camera_overlap_m", v.overlap, "m", "width of the band around a split line that both cameras see");
  cfg.bind("camera_height_m", v.camera_height, "m", "camera height above the field");
  cfg.bind("vision_rate_hz", s.vision_rate_hz, "Hz", "frames per simulated second, each camera");
  cfg.bind("geometry_period_s", v.geometry_period, "s", "simulated time between geometry packets");
  cfg.bind("vision_position_noise_m", v.position_noise, "m",
           "standard deviation of Gaussian noise on detected positions", true);
  cfg.bind("vision_orientation_noise_rad", v.orientation_noise, "rad",
           "standard deviation of Gaussian noise on detected robot headings", true);
  cfg.bind("vision_latency_s", v.latency, "s",
           "vision latency: packets leave this long (simulated time) after their capture time; "
           "t_sent says so, t_capture stays the capture");
  cfg.bind("vision_missed_detection", v.missed_detection, "-",
           "probability (0..1) that an object is missing from one camera's frame, drawn per object "
           "and camera", true);
  cfg.bind("vision_missed_ball", v.missed_ball, "-",
           "probability (0..1) that the ball is missing from one camera's frame, on top of "
           "vision_missed_detection");
  cfg.bind("vision_stamp_late_s", v.stamp_late, "s",
           "t_capture says each frame was captured this much later than it was (a vision that leaves "
           "part of its delay out of its stamp)");
  cfg.bind("vision_camera_offset_m", v.camera_offset, "m",
           "each camera's detections are off by this much, in a direction drawn per camera from the seed");
  cfg.bind("vision_ball_occlusion", v.ball_occlusion, "-",
           "a ball that a robot's body hides from a camera is not in that camera's frame");
  cfg.bind("vision_false_balls_per_robot_s", v.false_balls_per_robot_s, "1/s",
           "false ball detections at the ends of robots' dribbler bars, per robot and simulated second");
  cfg.bind("command_loss", s.command_loss, "-", "probability (0..1) that a team's RobotControl datagram is lost");
  cfg.bind("reply_loss", s.reply_loss, "-", "probability (0..1) that the answer to one is lost");
  cfg.bind("seed", s.seed, "-", "noise, missed and false detection and loss generator seed (same seed, same frames)");
  // The realism profiles: sets of the values above (and the camera overlap, latencies, noise).
  cfg.bind("realism", s.realism, "-",
           "realism profile: None or Realistic (deploy/config/realism/<name>.yaml) or a file's path: its "
           "noise, delays, losses and false detections go over this file's values, under the flags");
  cfg.profile("realism", std::string(TIKI_DEPLOY_DIR) + "/config/realism");
  cfg.bind("truth_rate_hz", s.truth_rate_hz, "Hz",
           "how often the ground truth goes out on sim/truth (simulated time)");

  cfg.bind("bind_address", net.bind_address, "IPv4", "address the simulation-protocol ports listen on");
  cfg.bind("control_port", net.control_port, "-", "simulator control (SimulatorCommand)");
  cfg.bind("blue_port", net.blue_port, "-", "blue robot control (RobotControl)");
  cfg.bind("yellow_port", net.yellow_port, "-", "yellow robot control (RobotControl)");
  cfg.bind("grsim_port", net.grsim_port, "-", "grSim's legacy commands and replacement (grSim_Packet)");
  cfg.bind("vision_address", net.vision_address, "IPv4", "vision multicast group");
  cfg.bind("vision_port", net.vision_port, "-", "vision multicast port (simulators use 10020)");
  cfg.bind("vision_interface", net.vision_interface, "-", "interface vision is sent on");

  return run_service(cfg, argc, argv, [&](Service& svc) {
    route_protobuf_log("sim");
    auto bound = [&](int port, const char* name) {
      return UdpSocket::bound(net.bind_address, sim::checked_port(port, name));
    };
    UdpSocket control = bound(net.control_port, "control_port");
    UdpSocket blue = bound(net.blue_port, "blue_port");
    UdpSocket yellow = bound(net.yellow_port, "yellow_port");
    UdpSocket grsim = bound(net.grsim_port, "grsim_port");
    UdpSocket vision_out = UdpSocket::multicast_sender(net.vision_interface);
    const Endpoint vision_to{net.vision_address, sim::checked_port(net.vision_port, "vision_port")};
    const sockaddr_in vision_addr = vision_to.sockaddr();
    const std::string vision_target = vision_to.str() + " on " + net.vision_interface;
    dds::Writer<tiki_msg_SimTruth> truth(svc.participant(), topics::sim_truth);

    sim::Simulation simulation(
        s, load_physics(physics()),
        {.vision = [&](const auto& packet) { return vision_out.send_to(proto::to_bytes(packet), vision_addr); },
         .vision_target = vision_target,
         .truth = [&](const sim::World& world) { truth.write(*sim::ground_truth(world, now_s())); }});
    for (const char* key : {"vision_position_noise_m", "vision_orientation_noise_rad",
                            "vision_missed_detection"}) {
      cfg.on_change(key, [&] { simulation.apply_live_settings(); });
    }

    using Bytes = std::span<const std::uint8_t>;
    svc.loop().on_datagram(control.fd(), [&](Bytes bytes, const sockaddr_in& from) {
      control.send_to(simulation.on_control(bytes, from), from);
    });
    svc.loop().on_datagram(blue.fd(), [&](Bytes bytes, const sockaddr_in& from) {
      if (const auto answer = simulation.on_robot_control(sim::Team::Blue, bytes, from)) blue.send_to(*answer, from);
    });
    svc.loop().on_datagram(yellow.fd(), [&](Bytes bytes, const sockaddr_in& from) {
      if (const auto answer = simulation.on_robot_control(sim::Team::Yellow, bytes, from)) {
        yellow.send_to(*answer, from);
      }
    });
    svc.loop().on_datagram(grsim.fd(), [&](Bytes bytes, const sockaddr_in& from) {
      simulation.on_grsim(bytes, from);
    });
    svc.loop().every(simulation.step_period_s(), [&] {
      svc.set_degraded(simulation.tick());
      svc.cycle_done();
    });

    spdlog::info("division {} field, {} robots a team, {} Hz steps, physics {}, realism {}; control {}:{}, "
                 "blue {}, yellow {}, grSim {}; vision {} at {} Hz from {} cameras, latency {} s, "
                 "missed {}; command latency {} s",
                 s.division, w.robots_per_team, w.step_hz, physics(), s.realism, net.bind_address,
                 net.control_port, net.blue_port, net.yellow_port, net.grsim_port,
                 vision_target, s.vision_rate_hz,
                 simulation.vision().cameras().size(), v.latency, v.missed_detection,
                 w.command_latency);
    svc.run();
    spdlog::info("{}", simulation.summary());
  });
}
