#include "tiki/gc/game_controller.hpp"

#include <algorithm>
#include <fstream>

#include <spdlog/spdlog.h>

#include "ssl_simulation_control.pb.h"
#include "tiki/common/config.hpp"
#include "tiki/gc/truth.hpp"
#include "tiki/proto/sim_replies.hpp"

namespace tiki::gc {

namespace {

std::uint16_t port_of(int v, const char* name) {
  if (v <= 0 || v > 65535) throw ConfigError(std::string(name) + " must be 1..65535");
  return static_cast<std::uint16_t>(v);
}

template <class Message>
std::vector<std::uint8_t> bytes_of(const Message& m) {
  const std::string s = m.SerializeAsString();
  return {s.begin(), s.end()};
}

Settings match_settings(const ControllerSettings& s, const Physics& physics) {
  if (!(s.rate_hz > 0) || s.duration_s < 0 || !(s.truth_timeout_s > 0)) {
    throw ConfigError("rate_hz and truth_timeout_s must be > 0, duration >= 0");
  }
  if (s.truth_source != "sim" && s.truth_source != "vision") {
    throw ConfigError("truth_source must be sim or vision, not '" + s.truth_source + "'");
  }
  Settings m = s.match;
  m.first_kickoff = team_named(s.first_kickoff, "first_kickoff");
  m.ball = physics.ball;
  m.robot = physics.ours;
  return m;
}

}  // namespace

Endpoint NetworkSettings::referee_to() const { return {group, port_of(port, "port")}; }
Endpoint NetworkSettings::sim_to() const {
  return {sim_address, port_of(sim_control_port, "sim_control_port")};
}
Endpoint NetworkSettings::vision_from() const { return {vision_group, port_of(vision_port, "vision_port")}; }

Team team_named(const std::string& text, const char* parameter) {
  if (text == "blue") return Team::Blue;
  if (text == "yellow") return Team::Yellow;
  throw ConfigError(std::string(parameter) + " must be blue or yellow, not '" + text + "'");
}

std::vector<TimeoutRequest> timeout_requests_from(const std::string& text, const char* parameter) {
  std::vector<TimeoutRequest> out;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t end = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, end - from);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      throw ConfigError(std::string(parameter) + ": '" + item + "' is not team:seconds");
    }
    std::size_t used = 0;
    double at = -1;
    try {
      at = std::stod(item.substr(colon + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() - colon - 1 || !(at >= 0)) {
      throw ConfigError(std::string(parameter) + ": '" + item + "' has no time in seconds >= 0");
    }
    out.push_back({team_named(item.substr(0, colon), parameter), at});
    from = end + 1;
  }
  return out;
}

GameController::GameController(const ControllerSettings& settings, const Physics& physics,
                               std::string sim_name, Outputs outputs, Clock clock)
    : settings_(settings),
      from_vision_(settings.truth_source == "vision"),
      sim_name_(std::move(sim_name)),
      out_(std::move(outputs)),
      clock_(std::move(clock)),
      match_(match_settings(settings, physics), clock_.steady()),
      vision_(physics, bad_vision_),
      bad_control_("gc simulator " + sim_name_),
      match_t_(clock_.steady()),
      match_start_(match_t_),
      timeouts_(timeout_requests_from(settings.timeout_requests, "timeout_requests")) {}

void GameController::on_truth(const tiki_msg_SimTruth& sample) {
  if (from_vision_) return;  // refereeing from the cameras
  std::string why;
  auto t = truth_from(sample, &why);
  if (!t) {
    bad_truth_.drop("non-finite truth", why);
    return;
  }
  take(*t);
}

void GameController::on_vision(std::span<const std::uint8_t> packet, double t_received, const std::string& sender) {
  if (!from_vision_) return;
  if (auto t = vision_.add(packet, t_received, sender)) take(*t);
}

void GameController::take(const Truth& t) {
  // The match runs on the simulator's time (the cameras': this host's clock): a paused or sped-up
  // simulation keeps the rules' clock (a gap or a restart of the simulator counts as at most
  // kMaxTruthStepS).
  if (last_t_sim_ >= 0) match_t_ += std::clamp(t.t_sim - last_t_sim_, 0.0, kMaxTruthStepS);
  last_t_sim_ = t.t_sim;
  match_.on_truth(t, match_t_);
  last_truth_ = clock_.steady();
  flush();
}

void GameController::on_sim_response(std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
  // Both forms of SimulatorError: the message at 2 (grSim, ER-Force, tiki-sim) or at 3 (league).
  const auto errors = proto::read_simulator_response(bytes);
  if (!errors) {
    bad_control_.drop("unparsable response",
                      std::to_string(bytes.size()) + " bytes from " + Endpoint::from(from).str());
    return;
  }
  ++answers_;
  unanswered_since_ = answers_ >= teleports_sent_ ? -1 : clock_.steady();
  if (warned_silent_) spdlog::info("simulator control answers again");
  warned_silent_ = false;
  for (const auto& e : *errors) {
    // Once per kind: ER-Force repeats an error every tick until its cause goes away.
    if (refusals_logged_.size() < 64 && refusals_logged_.insert(e.code).second) {
      spdlog::warn("simulator refused a teleport: {}", e.text());
    }
  }
}

void GameController::update() {
  // Before the simulator speaks the match's opening HALT runs on this host's clock.
  if (last_t_sim_ < 0) match_t_ = std::max(match_t_, clock_.steady());
  while (!timeouts_.empty() && match_t_ - match_start_ >= timeouts_.front().at_s) {
    match_.request_timeout(timeouts_.front().team);
    timeouts_.erase(timeouts_.begin());
  }
  match_.update(match_t_);
  flush();
}

void GameController::send_referee() {
  if (out_.referee) out_.referee(bytes_of(match_.referee(match_t_, clock_.wall())));
}

// After every input: the teleports the match asked for, and a packet at once on a change.
void GameController::flush() {
  for (const auto& tp : match_.take_teleports()) {
    ssl::SimulatorCommand cmd;
    auto* b = cmd.mutable_control()->mutable_teleport_ball();
    b->set_x(static_cast<float>(tp.pos.x));
    b->set_y(static_cast<float>(tp.pos.y));
    b->set_z(0.0F);
    b->set_vx(0.0F);
    b->set_vy(0.0F);
    b->set_vz(0.0F);
    if (out_.simulator) out_.simulator(bytes_of(cmd));
    ++teleports_sent_;
    if (unanswered_since_ < 0) unanswered_since_ = clock_.steady();
    spdlog::debug("teleport ball to ({:.2f}, {:.2f})", tp.pos.x, tp.pos.y);
  }
  if (match_.take_changed()) send_referee();
}

std::string GameController::check_health() {
  const double now = clock_.steady();
  if (!warned_silent_ && unanswered_since_ >= 0 && now - unanswered_since_ > kAnswerTimeoutS) {
    spdlog::warn("simulator control at {}: no answer to {} of {} teleports", sim_name_,
                 teleports_sent_ - answers_, teleports_sent_);
    warned_silent_ = true;
  }
  if (last_truth_ < 0 || now - last_truth_ > settings_.truth_timeout_s) {
    return from_vision_ ? "no vision frames" : "no sim/truth";
  }
  return "";
}

void GameController::finish() {
  const auto summary = match_.summary(match_t_);
  std::string written = "not written (no --summary)";
  const std::string table = table_text(summary);
  if (!settings_.summary_path.empty()) {
    std::ofstream out(settings_.summary_path);
    out << summary.dump(2) << "\n";
    // The table beside it: summary.json -> summary.txt.
    std::string text_path = settings_.summary_path;
    const auto dot = text_path.rfind('.');
    text_path = (dot == std::string::npos ? text_path : text_path.substr(0, dot)) + ".txt";
    std::ofstream(text_path) << table;
    written = out ? "written to " + settings_.summary_path + " and " + text_path
                  : "NOT written: cannot write " + settings_.summary_path;
  }
  spdlog::info("{}", table);
  spdlog::info("match summary: blue {} : {} yellow, {} shots, {} of {} passes, {} fouls, possession "
               "blue {:.0f}% yellow {:.0f}%, {:.1f} s, {}; {}",
               summary["score"]["blue"].get<int>(), summary["score"]["yellow"].get<int>(),
               summary["shots"].get<int>(), summary["passes"].get<int>(),
               summary["passes_tried"].get<int>(), summary["fouls"].get<int>(),
               summary["possession"]["blue"].get<double>() * 100.0,
               summary["possession"]["yellow"].get<double>() * 100.0,
               summary["run_time_s"].get<double>(), summary["stage"].get<std::string>(), written);
}

}  // namespace tiki::gc
