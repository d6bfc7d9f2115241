#include "tiki/sim/simulation.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "tiki/common/udp.hpp"
#include "tiki/proto/bytes.hpp"

namespace tiki::sim {

namespace {

// The longest one tick may step before it gives up catching up (and says so).
constexpr double kTickBudgetS = 0.05;

WorldConfig world_config(const Settings& s, const Physics& physics) {
  const Division d = division_named(s.division);
  WorldConfig wc = s.world;
  wc.field = field_of(d);
  wc.markings = FieldMarkings::division(d);
  wc.robot = physics.ours;
  wc.ball = physics.ball;
  return wc;
}

VisionConfig vision_config(const Settings& s) {
  if (!(s.vision_rate_hz > 0)) throw std::invalid_argument("vision_rate_hz must be positive");
  if (!(s.simulation_speed >= 0 && s.simulation_speed <= kMaxSimulationSpeed)) {
    throw std::invalid_argument(fmt::format("simulation_speed must be 0..{:g}", kMaxSimulationSpeed));
  }
  VisionConfig vc = s.vision;
  vc.seed = static_cast<std::uint64_t>(s.seed);
  return vc;
}


}  // namespace

Division division_named(const std::string& name) {
  if (name == "A" || name == "a") return Division::A;
  if (name == "B" || name == "b") return Division::B;
  throw std::invalid_argument("division must be A or B, not '" + name + "'");
}

std::uint16_t checked_port(int value, const char* name) {
  if (value < 1 || value > 65535) throw std::invalid_argument(std::string(name) + " must be 1..65535");
  return static_cast<std::uint16_t>(value);
}

Simulation::Simulation(const Settings& settings, const Physics& physics, Outputs outputs,
                       std::function<double()> clock)
    : settings_(settings),
      out_(std::move(outputs)),
      clock_(std::move(clock)),
      world_(world_config(settings, physics)),
      vision_(world_.config(), vision_config(settings)),
      vision_delay_(settings.vision.latency),
      protocol_(world_, bad_),
      vision_period_(1.0 / settings.vision_rate_hz),
      truth_period_(1.0 / std::max(1.0, settings.truth_rate_hz)),
      loss_rng_(static_cast<std::uint64_t>(settings.seed) ^ 0xda942042e4dd58b5ULL),
      last_tick_(clock_()) {
  protocol_.set_simulation_speed(settings.simulation_speed);
  for (double p : {settings.command_loss, settings.reply_loss}) {
    if (!(p >= 0 && p <= 1)) throw std::invalid_argument("command and reply loss must be in [0, 1]");
  }
}

std::string Simulation::tick() {
  const double now = clock_();
  owed_ += (now - last_tick_) * protocol_.simulation_speed();
  last_tick_ = now;
  const double deadline = now + kTickBudgetS;
  while (owed_ >= world_.dt()) {
    world_.step();
    owed_ -= world_.dt();
    if (world_.time() + 1e-9 >= next_vision_) {
      vision_delay_.push(world_.time(), vision_.frame(world_));
      next_vision_ += vision_period_;
      if (next_vision_ < world_.time()) next_vision_ = world_.time() + vision_period_;
    }
    send_vision();
    if (world_.time() + 1e-9 >= next_truth_) {
      if (out_.truth) out_.truth(world_);
      next_truth_ = world_.time() + truth_period_;
    }
    if (clock_() > deadline) break;
  }
  if (owed_ >= world_.dt()) {
    owed_ = 0.0;  // what it could not step in time is dropped, not owed forever
    return fmt::format("cannot keep up with simulation speed {:g}", protocol_.simulation_speed());
  }
  return "";
}

// Frames wait in vision_delay_ for the vision latency; sent once due.
void Simulation::send_vision() {
  for (const auto& packet : vision_delay_.due(world_.time())) {
    const bool ok = !out_.vision || out_.vision(packet);
    if (ok == vision_failing_) {
      if (ok) spdlog::info("vision packets go out again");
      else spdlog::warn("cannot send vision to {}", out_.vision_target);
      vision_failing_ = !ok;
    }
  }
}

// One log line per new peer on a port, never per packet.
void Simulation::note_peer(const char* port, const sockaddr_in& from) {
  const std::string who = Endpoint::from(from).str();
  if (peers_[port].insert(who).second) spdlog::info("{} packets from {}", port, who);
}

std::vector<std::uint8_t> Simulation::on_control(std::span<const std::uint8_t> bytes,
                                                 const sockaddr_in& from) {
  note_peer("simulator control", from);
  return proto::to_bytes(protocol_.simulator_command(bytes));
}

std::optional<std::vector<std::uint8_t>> Simulation::on_robot_control(Team team, std::span<const std::uint8_t> bytes,
                                                                      const sockaddr_in& from) {
  note_peer(team == Team::Blue ? "blue robot control" : "yellow robot control", from);
  auto lost = [&](double p) { return p > 0 && std::bernoulli_distribution(p)(loss_rng_); };
  if (lost(settings_.command_loss)) {
    ++commands_lost_;
    return std::nullopt;
  }
  auto answer = proto::to_bytes(protocol_.robot_control(team, bytes));
  if (lost(settings_.reply_loss)) {
    ++replies_lost_;
    return std::nullopt;
  }
  return answer;
}

void Simulation::on_grsim(std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
  note_peer("grSim commands", from);
  protocol_.grsim_packet(bytes);
}

void Simulation::apply_live_settings() {
  const VisionConfig& v = settings_.vision;
  vision_.set_noise(v.position_noise, v.orientation_noise);
  try {
    vision_.set_missed_detection(v.missed_detection);
  } catch (const std::invalid_argument& e) {
    spdlog::warn("vision_missed_detection {} refused: {}", v.missed_detection, e.what());
  }
}

std::string Simulation::summary() const {
  return fmt::format("simulated {:.1f} s in {} steps, {} kicks, {} bad inputs, {} commands and {} replies "
                     "lost on purpose", world_.time(), world_.steps(), world_.kicks(), bad_.total(),
                     commands_lost_, replies_lost_);
}

}  // namespace tiki::sim
