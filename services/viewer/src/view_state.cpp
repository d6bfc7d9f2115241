#include "tiki/viewer/view_state.hpp"

namespace tiki::viewer {

namespace {

// The sample's key field for a keyed topic ("" for a topic with one sample).
std::string key_field(const std::string& topic) {
  if (topic == "system/status") return "instance";
  if (topic == "pass/map" || topic == "shot/map" || topic == "run/map") return "shard";
  if (topic == "decision/intent" || topic == "skills/state" || topic == "control/command" || topic == "radio/feedback") {
    return "robot_id";
  }
  return "";
}

}  // namespace

std::optional<std::string> ViewState::sample_key(const std::string& topic, const nlohmann::json& sample) {
  const std::string field = key_field(topic);
  if (field.empty()) return "";
  const auto it = sample.find(field);
  if (it == sample.end()) return std::nullopt;
  return it->is_string() ? it->get<std::string>() : it->dump();
}

void ViewState::on(const std::string& topic, const nlohmann::json& sample, double t) {
  const auto key = sample_key(topic, sample);
  if (!key) return;
  std::lock_guard<std::mutex> lock(m_);
  if (key->empty()) topics_[topic] = sample;
  else topics_[topic][*key] = sample;
  t_[topic] = t;
  ++updates_;
}

nlohmann::json ViewState::snapshot(double now) {
  std::lock_guard<std::mutex> lock(m_);
  watched_ = now;
  nlohmann::json age = nlohmann::json::object();
  for (const auto& [topic, t] : t_) age[topic] = now - t;
  return {{"t", now}, {"updates", updates_}, {"topics", topics_}, {"age", age}};
}

bool ViewState::report(const nlohmann::json& r, double t) {
  if (!r.is_object() || !r.contains("page") || !r["page"].is_string()) return false;
  std::lock_guard<std::mutex> lock(m_);
  pages_[r["page"].get<std::string>()] = {r, t};
  return true;
}

nlohmann::json ViewState::pages(double now, double within) const {
  std::lock_guard<std::mutex> lock(m_);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [id, entry] : pages_) {
    if (now - entry.second <= within) out.push_back(entry.first);
  }
  return out;
}

bool ViewState::wanted(const std::string& topic, double now, double within) const {
  if (topic == "vision/geometry" || topic == "game/referee" || topic == "system/status") return true;
  std::lock_guard<std::mutex> lock(m_);
  return now - watched_ <= within;
}

std::uint64_t ViewState::updates() const {
  std::lock_guard<std::mutex> lock(m_);
  return updates_;
}

}  // namespace tiki::viewer
