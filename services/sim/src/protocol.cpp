#include "tiki/sim/protocol.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace tiki::sim {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRpmToRadPerS = 2.0 * std::numbers::pi / 60.0;

template <class Message>
bool decode(Message& msg, std::span<const std::uint8_t> bytes) {
  // Partial parse plus our own check: protobuf's full parse logs every packet missing a field.
  return msg.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) &&
         msg.IsInitialized();
}

template <class Response>
void add_error(Response& out, const char* code, const std::string& message) {
  auto* e = out.add_errors();
  e->set_code(code);
  e->set_message(message);
}

// "blue 3", "yellow 0", "? 5" (no team), for the log and the errors.
std::string named(const ssl::RobotId& id) {
  return fmt::format("{} {}", id.team() == ssl::BLUE ? "blue" : id.team() == ssl::YELLOW ? "yellow" : "?", id.id());
}

bool finite(std::initializer_list<float> values) {
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

ssl::deployed::RobotControlResponse Protocol::robot_control(Team team,
                                                            std::span<const std::uint8_t> bytes) {
  ssl::deployed::RobotControlResponse out;
  ssl::RobotControl msg;
  if (!decode(msg, bytes)) {
    const std::string what =
        fmt::format("{} bytes on the {} port are no RobotControl", bytes.size(), team_name(team));
    bad_.drop("undecodable robot control", what);
    add_error(out, error_code::kInvalidMessage, what);
  } else {
    for (const auto& cmd : msg.robot_commands()) apply(team, cmd, out);
  }
  for (const Robot& r : world_.robots()) {
    if (r.team != team) continue;
    auto* f = out.add_feedback();
    f->set_id(static_cast<std::uint32_t>(r.id));  // the port says the team
    f->set_dribbler_ball_contact(r.ball_contact);
  }
  return out;
}

bool Protocol::apply(Team team, const ssl::RobotCommand& in,
                     ssl::deployed::RobotControlResponse& out) {
  const std::string who = fmt::format("{} robot {}", team_name(team), in.id());
  auto refuse = [&](const char* kind, const char* code, const std::string& why) {
    bad_.drop(kind, who + ": " + why);
    add_error(out, code, who + ": " + why);
    return false;
  };
  Robot* robot = in.id() < static_cast<std::uint32_t>(kMaxRobotsPerTeam)
                     ? world_.find(team, static_cast<int>(in.id()))
                     : nullptr;
  if (robot == nullptr)
    return refuse("unknown robot", error_code::kUnknownRobot, "not on the field");

  RobotCommand c = robot->latest_command();
  if (in.has_move_command()) {
    const auto& m = in.move_command();
    switch (m.command_case()) {
      case ssl::RobotMoveCommand::kLocalVelocity: {
        const auto& v = m.local_velocity();
        if (!finite({v.forward(), v.left(), v.angular()})) {
          return refuse("invalid command", error_code::kInvalidCommand, "velocity is not finite");
        }
        c.frame = RobotCommand::Frame::Local;
        c.v1 = v.forward();
        c.v2 = v.left();
        c.angular = v.angular();
        break;
      }
      case ssl::RobotMoveCommand::kGlobalVelocity: {
        const auto& v = m.global_velocity();
        if (!finite({v.vel_x(), v.vel_y(), v.vel_angular()})) {
          return refuse("invalid command", error_code::kInvalidCommand, "velocity is not finite");
        }
        c.frame = RobotCommand::Frame::Global;
        c.v1 = v.vel_x();
        c.v2 = v.vel_y();
        c.angular = v.vel_angular();
        break;
      }
      case ssl::RobotMoveCommand::kWheelVelocity: {
        return refuse("unsupported command", error_code::kUnsupported,
                      "wheel velocities are not simulated; send local or global velocity");
      }
      case ssl::RobotMoveCommand::COMMAND_NOT_SET:
        break;  // no new motion: keeps moving as before
    }
  }
  if (!finite({in.kick_speed(), in.kick_angle(), in.dribbler_speed()})) {
    return refuse("invalid command", error_code::kInvalidCommand, "kick or dribbler is not finite");
  }
  if (in.kick_speed() < 0) {
    return refuse("invalid command", error_code::kInvalidCommand,
                  fmt::format("negative kick speed {} m/s", in.kick_speed()));
  }
  if (in.kick_angle() < 0 || in.kick_angle() >= 90) {
    return refuse("invalid command", error_code::kInvalidCommand,
                  fmt::format("kick angle {} deg is outside [0, 90)", in.kick_angle()));
  }
  // Absent kick and dribbler fields mean off, as the protocol's defaults say.
  c.kick_speed = in.kick_speed();
  c.kick_angle = in.kick_angle() * kDegToRad;
  c.dribbler = in.dribbler_speed() * kRpmToRadPerS;
  world_.command(*robot, c);
  return true;
}

ssl::deployed::SimulatorResponse Protocol::simulator_command(std::span<const std::uint8_t> bytes) {
  ssl::deployed::SimulatorResponse out;
  ssl::SimulatorCommand msg;
  if (!decode(msg, bytes)) {
    const std::string what =
        fmt::format("{} bytes on the control port are no SimulatorCommand", bytes.size());
    bad_.drop("undecodable simulator command", what);
    add_error(out, error_code::kInvalidMessage, what);
    return out;
  }
  if (msg.has_config()) {
    const auto& config = msg.config();
    for (const auto& spec : config.robot_specs()) robot_spec(spec, out);
    if (config.has_geometry() || config.has_realism_config() || config.has_vision_port()) {
      bad_.drop("unsupported command", "simulator configuration beyond robot specs");
      add_error(out, error_code::kUnsupported,
                "simulator geometry, realism and vision port are not configurable: set tiki-sim's "
                "parameters instead");
    }
  }
  if (!msg.has_control()) return out;
  const auto& control = msg.control();
  if (control.has_teleport_ball()) teleport_ball(control.teleport_ball(), out);
  for (const auto& t : control.teleport_robot()) teleport_robot(t, out);
  if (control.has_simulation_speed()) {
    const float s = control.simulation_speed();
    if (!std::isfinite(s) || s < 0 || s > kMaxSimulationSpeed) {
      const std::string why =
          fmt::format("simulation speed {} is outside [0, {}]", s, kMaxSimulationSpeed);
      bad_.drop("invalid simulation speed", why);
      add_error(out, error_code::kInvalidSpeed, why);
    } else if (s != speed_) {
      spdlog::info("simulation speed {} (was {})", s, speed_);
      speed_ = s;
    }
  }
  return out;
}

// A robot's spec: what it sets replaces that robot's (its body, top speed and accelerations, bar,
// kicker); what it leaves out stays. The dribbler's width has no field in the league's message.
void Protocol::robot_spec(const ssl::RobotSpecs& in, ssl::deployed::SimulatorResponse& out) {
  const auto team_in = in.id().team();
  const std::string who = "robot spec " + named(in.id());
  auto refuse = [&](const std::string& why) {
    bad_.drop("invalid robot spec", who + ": " + why);
    add_error(out, error_code::kInvalidSpec, who + ": " + why);
  };
  if (team_in != ssl::BLUE && team_in != ssl::YELLOW) return refuse("no team");
  if (!in.id().has_id() || in.id().id() >= static_cast<std::uint32_t>(kMaxRobotsPerTeam)) {
    return refuse(fmt::format("robot ids are 0..{}", kMaxRobotsPerTeam - 1));
  }
  const Team team = team_in == ssl::BLUE ? Team::Blue : Team::Yellow;
  const int id = static_cast<int>(in.id().id());
  const Robot* now = world_.find(team, id);
  model::RobotParams spec = now != nullptr ? now->spec : world_.config().robot;
  if (in.has_radius()) spec.radius = in.radius();
  if (in.has_height()) spec.height = in.height();
  if (in.has_center_to_dribbler()) spec.center_to_dribbler = in.center_to_dribbler();
  if (in.has_max_linear_kick_speed()) spec.kick_flat_max = in.max_linear_kick_speed();
  if (in.has_max_chip_kick_speed()) spec.kick_chip_max = in.max_chip_kick_speed();
  if (in.has_limits()) {
    const auto& l = in.limits();
    if (l.has_vel_absolute_max()) spec.max_speed = l.vel_absolute_max();
    if (l.has_acc_speedup_absolute_max()) spec.max_accel = l.acc_speedup_absolute_max();
    if (l.has_acc_brake_absolute_max()) spec.max_brake = l.acc_brake_absolute_max();
    if (l.has_acc_speedup_angular_max()) spec.max_angular_accel = l.acc_speedup_angular_max();
  }
  // A team sends its specs again and again (a simulator may start after it): said once, when
  // they change a robot on the field. (The spec is doubles only: compared byte by byte.)
  const bool changed = now != nullptr && std::memcmp(&now->spec, &spec, sizeof spec) != 0;
  if (!world_.set_spec(team, id, spec)) {
    return refuse("not a body: sizes, speeds and kicker limits must be positive and finite, the "
                  "dribbler bar within the radius");
  }
  spdlog::log(changed ? spdlog::level::info : spdlog::level::debug, "{}: radius {:.3f} m, dribbler bar {:.4f} m from the centre, kicks to {:.2f} (flat) / {:.2f} "
               "(chip) m/s, {:.2f} m/s", who, spec.radius, spec.center_to_dribbler, spec.kick_flat_max,
               spec.kick_chip_max, spec.max_speed);
}

void Protocol::teleport_ball(const ssl::TeleportBall& t, ssl::deployed::SimulatorResponse& out) {
  auto refuse = [&](const char* code, const std::string& why) {
    bad_.drop("invalid teleport", "ball: " + why);
    add_error(out, code, "ball: " + why);
  };
  if (t.by_force()) return refuse(error_code::kUnsupported, "teleport by force is not simulated");
  if (!finite({t.x(), t.y(), t.z(), t.vx(), t.vy(), t.vz()})) {
    return refuse(error_code::kInvalidTeleport, "a value is not finite");
  }
  const Field& f = world_.config().field;
  const double r = world_.config().ball.radius;
  Ball b = world_.ball();
  if (t.has_x()) b.pos.x = t.x();
  if (t.has_y()) b.pos.y = t.y();
  if (std::abs(b.pos.x) > wall_x(f) - r || std::abs(b.pos.y) > wall_y(f) - r || t.z() < 0) {
    return refuse(
        error_code::kInvalidTeleport,
        fmt::format("({:.3f}, {:.3f}, {:.3f}) m is outside the walls", b.pos.x, b.pos.y, t.z()));
  }
  // Unset velocities are zero: a teleported ball lies still unless told otherwise.
  b.z = t.z();
  b.vel = {t.vx(), t.vy()};
  b.vz = t.vz();
  b.hops = 0;
  b.sliding = !t.roll() && b.vel.norm() > 0;  // sliding: without spin, as from a kicker
  b.spin = {};
  world_.set_ball(b);
  if (t.teleport_safely()) world_.clear_around_ball(0.05);
  spdlog::debug("ball teleported to ({:.3f}, {:.3f}) m", b.pos.x, b.pos.y);
}

void Protocol::teleport_robot(const ssl::TeleportRobot& t, ssl::deployed::SimulatorResponse& out) {
  const auto team_in = t.id().team();
  const std::string who = "robot " + named(t.id());
  auto refuse = [&](const char* code, const std::string& why) {
    bad_.drop("invalid teleport", who + ": " + why);
    add_error(out, code, who + ": " + why);
  };
  if (team_in != ssl::BLUE && team_in != ssl::YELLOW) {
    return refuse(error_code::kInvalidTeleport, "no team");
  }
  if (!t.id().has_id() || t.id().id() >= static_cast<std::uint32_t>(kMaxRobotsPerTeam)) {
    return refuse(error_code::kInvalidTeleport,
                  fmt::format("robot ids are 0..{}", kMaxRobotsPerTeam - 1));
  }
  if (t.by_force()) return refuse(error_code::kUnsupported, "teleport by force is not simulated");
  const Team team = team_in == ssl::BLUE ? Team::Blue : Team::Yellow;
  const int id = static_cast<int>(t.id().id());
  if (t.has_present() && !t.present()) {
    if (world_.remove_robot(team, id)) spdlog::info("{} removed", who);
    return;
  }
  if (!finite({t.x(), t.y(), t.orientation(), t.v_x(), t.v_y(), t.v_angular()})) {
    return refuse(error_code::kInvalidTeleport, "a value is not finite");
  }
  Robot* robot = world_.find(team, id);
  if (robot == nullptr) {
    if (!t.present()) return refuse(error_code::kUnknownRobot, "not on the field (present unset)");
    if (!t.has_x() || !t.has_y())
      return refuse(error_code::kInvalidTeleport, "a new robot needs x and y");
  }
  const Field& f = world_.config().field;
  const double r = world_.config().robot.radius;
  const Vec2 pos{t.has_x() ? t.x() : robot->pos.x, t.has_y() ? t.y() : robot->pos.y};
  if (std::abs(pos.x) > wall_x(f) - r || std::abs(pos.y) > wall_y(f) - r) {
    return refuse(error_code::kInvalidTeleport,
                  fmt::format("({:.3f}, {:.3f}) m is outside the walls", pos.x, pos.y));
  }
  if (robot == nullptr) {
    world_.add_robot(team, id, pos, t.orientation());
    robot = world_.find(team, id);
    spdlog::info("{} added at ({:.3f}, {:.3f}) m", who, pos.x, pos.y);
  }
  robot->pos = pos;
  if (t.has_orientation()) robot->heading = wrap_angle(t.orientation());
  robot->vel = {t.v_x(), t.v_y()};
  robot->angular = t.v_angular();
  spdlog::debug("{} teleported to ({:.3f}, {:.3f}) m", who, pos.x, pos.y);
}

void Protocol::grsim_packet(std::span<const std::uint8_t> bytes) {
  ssl::grSim_Packet msg;
  if (!decode(msg, bytes)) {
    bad_.drop("undecodable grSim packet", fmt::format("{} bytes are no grSim_Packet", bytes.size()));
    return;
  }
  if (msg.has_commands()) {
    const Team team = msg.commands().isteamyellow() ? Team::Yellow : Team::Blue;
    for (const auto& c : msg.commands().robot_commands()) grsim_command(team, c);
  }
  if (msg.has_replacement()) {
    const auto& r = msg.replacement();
    if (r.has_ball()) grsim_ball(r.ball());
    for (const auto& robot : r.robots()) grsim_robot(robot);
  }
}

void Protocol::grsim_command(Team team, const ssl::grSim_Robot_Command& in) {
  const std::string who = fmt::format("grSim {} robot {}", team_name(team), in.id());
  Robot* robot = in.id() < static_cast<std::uint32_t>(kMaxRobotsPerTeam)
                     ? world_.find(team, static_cast<int>(in.id()))
                     : nullptr;
  if (robot == nullptr) return bad_.drop("unknown robot", who + ": not on the field");
  if (in.wheelsspeed()) {
    return bad_.drop("unsupported command", who + ": wheel speeds are not simulated");
  }
  if (!finite({in.veltangent(), in.velnormal(), in.velangular(), in.kickspeedx(),
               in.kickspeedz()})) {
    return bad_.drop("invalid command", who + ": a value is not finite");
  }
  if (in.kickspeedx() < 0 || in.kickspeedz() < 0) {
    return bad_.drop("invalid command", fmt::format("{}: negative kick speed ({}, {}) m/s", who,
                                                    in.kickspeedx(), in.kickspeedz()));
  }
  RobotCommand c;
  c.frame = RobotCommand::Frame::Local;
  c.v1 = in.veltangent();
  c.v2 = in.velnormal();
  c.angular = in.velangular();
  // Flat and upward speeds: a chip when it goes up, at the angle they make.
  c.kick_speed = std::hypot(in.kickspeedx(), in.kickspeedz());
  c.kick_angle = in.kickspeedz() > 0 ? std::atan2(in.kickspeedz(), in.kickspeedx()) : 0.0;
  c.dribbler = in.spinner() ? kGrSimDribbler : 0.0;
  world_.command(*robot, c);
}

void Protocol::grsim_ball(const ssl::grSim_BallReplacement& in) {
  if (!std::isfinite(in.x()) || !std::isfinite(in.y()) || !std::isfinite(in.vx()) ||
      !std::isfinite(in.vy())) {
    return bad_.drop("invalid teleport", "grSim ball: a value is not finite");
  }
  const Field& f = world_.config().field;
  const double r = world_.config().ball.radius;
  Ball b = world_.ball();
  if (in.has_x()) b.pos.x = in.x();
  if (in.has_y()) b.pos.y = in.y();
  if (std::abs(b.pos.x) > wall_x(f) - r || std::abs(b.pos.y) > wall_y(f) - r) {
    return bad_.drop("invalid teleport", fmt::format("grSim ball: ({:.3f}, {:.3f}) m is outside "
                                                     "the walls",
                                                     b.pos.x, b.pos.y));
  }
  // On the ground, rolling at the given velocity (unset: still), as grSim places it.
  b.z = 0.0;
  b.vz = 0.0;
  b.vel = {in.vx(), in.vy()};
  b.hops = 0;
  b.sliding = false;
  world_.set_ball(b);
  spdlog::debug("grSim: ball placed at ({:.3f}, {:.3f}) m", b.pos.x, b.pos.y);
}

void Protocol::grsim_robot(const ssl::grSim_RobotReplacement& in) {
  const Team team = in.yellowteam() ? Team::Yellow : Team::Blue;
  const std::string who = fmt::format("grSim {} robot {}", team_name(team), in.id());
  if (in.id() >= static_cast<std::uint32_t>(kMaxRobotsPerTeam)) {
    return bad_.drop("invalid teleport",
                     fmt::format("{}: robot ids are 0..{}", who, kMaxRobotsPerTeam - 1));
  }
  const int id = static_cast<int>(in.id());
  if (in.has_turnon() && !in.turnon()) {
    if (world_.remove_robot(team, id)) spdlog::info("{} removed", who);
    return;
  }
  if (!std::isfinite(in.x()) || !std::isfinite(in.y()) || !std::isfinite(in.dir())) {
    return bad_.drop("invalid teleport", who + ": a value is not finite");
  }
  const Field& f = world_.config().field;
  const double radius = world_.config().robot.radius;
  const Vec2 pos{in.x(), in.y()};
  if (std::abs(pos.x) > wall_x(f) - radius || std::abs(pos.y) > wall_y(f) - radius) {
    return bad_.drop("invalid teleport", fmt::format("{}: ({:.3f}, {:.3f}) m is outside the walls",
                                                     who, pos.x, pos.y));
  }
  const double heading = in.dir() * kDegToRad;
  Robot* robot = world_.find(team, id);
  if (robot == nullptr) {
    world_.add_robot(team, id, pos, heading);
    spdlog::info("{} added at ({:.3f}, {:.3f}) m", who, pos.x, pos.y);
    return;
  }
  robot->pos = pos;
  robot->heading = wrap_angle(heading);
  robot->vel = {};
  robot->angular = 0.0;
  spdlog::debug("{} placed at ({:.3f}, {:.3f}) m", who, pos.x, pos.y);
}

}  // namespace tiki::sim
