#include "tiki/viewer/log_view.hpp"

#include <algorithm>
#include <limits>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/json.hpp"
#include "tiki/record/log_file.hpp"
#include "tiki/referee/decoder.hpp"
#include "tiki/viewer/view_state.hpp"
#include "tiki/vision/decoder.hpp"
#include "tiki/worldmodel/world_builder.hpp"

namespace tiki::viewer {

namespace {

// A keyed topic's sample older than this at t is no longer shown (a robot's intent from long ago).
constexpr double kKeyedShownS = 1.0;
constexpr double kWorldRate = 30.0;  // world states kept a second: the page's smooth motion, half the memory

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

// The newest entry of s at or before t, or nullptr.
const std::pair<double, std::string>* at(const std::vector<std::pair<double, std::string>>& s, double t) {
  auto it = std::upper_bound(s.begin(), s.end(), t, [](double v, const auto& e) { return v < e.first; });
  return it == s.begin() ? nullptr : &*std::prev(it);
}

}  // namespace

LogView::LogView(const std::string& log, const std::string& topics_log, tiki_msg_TeamColor our_color,
                 const Physics& physics) {
  BadInput bad("viewer log");
  vision::Decoder vision(bad);
  referee::Settings rs;
  rs.our_color = our_color;
  referee::Decoder referee(rs, bad);
  worldmodel::Settings ws;
  ws.our_color = our_color;
  ws.set_physics(physics);
  worldmodel::WorldBuilder world(ws);
  begin_ = std::numeric_limits<double>::infinity();
  end_ = -begin_;
  record::LogReader reader(log);
  while (auto m = reader.next()) {
    const double t = seconds(m->t_ns);
    begin_ = std::min(begin_, t);
    end_ = std::max(end_, t);
    if (m->type == record::MessageType::Vision2014) {
      auto d = vision.decode(m->data, t, "log");
      if (d.geometry) {
        world.set_geometry(**d.geometry);
        add("vision/geometry", to_json(**d.geometry), t);
      }
      if (d.frame && world.add_frame(**d.frame)) {
        auto w = world.build(t);
        if (t - last_world_ >= 1.0 / kWorldRate - 1e-3) {  // a millisecond for the clock's jitter
          add("world/state", to_json(*w), t);
          last_world_ = t;
        }
      }
    } else if (m->type == record::MessageType::Refbox2013) {
      if (auto r = referee.decode(m->data, t, "log")) {
        world.set_referee(**r);
        add("game/referee", to_json(**r), t);
      }
    }
  }
  if (!topics_log.empty()) {
    record::LogReader topics(topics_log);
    while (auto m = topics.next()) {
      if (m->type != record::MessageType::TikiTopicJson) continue;
      const auto j = nlohmann::json::parse(m->data.begin(), m->data.end(), nullptr, false);
      if (!j.is_object() || !j.contains("topic") || !j.contains("sample") || !j["topic"].is_string()) {
        bad.drop("topic message not JSON", std::to_string(m->data.size()) + " bytes");
        continue;
      }
      // The world, the geometry and the referee come from the league's log, once.
      const std::string topic = j["topic"].get<std::string>();
      if (topic == "world/state" || topic == "vision/geometry" || topic == "game/referee") continue;
      add(topic, j["sample"], seconds(m->t_ns));
    }
  }
  for (auto& [_, s] : topics_) std::stable_sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [_, keys] : keyed_) {
    for (auto& [__, s] : keys) std::stable_sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  if (samples_ == 0) begin_ = end_ = 0;
}

void LogView::add(const std::string& topic, const nlohmann::json& sample, double t) {
  const auto key = ViewState::sample_key(topic, sample);
  if (!key) return;
  std::string text = sample.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (key->empty()) topics_[topic].emplace_back(t, std::move(text));
  else keyed_[topic][*key].emplace_back(t, std::move(text));
  ++samples_;
}

nlohmann::json LogView::snapshot(double t) const {
  nlohmann::json topics = nlohmann::json::object(), age = nlohmann::json::object();
  for (const auto& [topic, s] : topics_) {
    if (const auto* e = at(s, t)) {
      topics[topic] = nlohmann::json::parse(e->second);
      age[topic] = t - e->first;
    }
  }
  for (const auto& [topic, keys] : keyed_) {
    for (const auto& [key, s] : keys) {
      const auto* e = at(s, t);
      if (e == nullptr || t - e->first > kKeyedShownS) continue;
      topics[topic][key] = nlohmann::json::parse(e->second);
      age[topic] = std::min(age.value(topic, 1e9), t - e->first);
    }
  }
  return {{"topics", topics}, {"age", age}};
}

double Playback::at(double now) const {
  return std::clamp(paused_ ? t_ : t_ + (now - wall_) * speed_, begin_, end_);
}

bool Playback::control(const nlohmann::json& c, double now) {
  if (!c.is_object()) return false;
  t_ = at(now);
  wall_ = now;
  if (c.contains("t") && c["t"].is_number()) t_ = std::clamp(c["t"].get<double>(), begin_, end_);
  if (c.contains("pause") && c["pause"].is_boolean()) paused_ = c["pause"].get<bool>();
  if (c.contains("speed") && c["speed"].is_number()) speed_ = std::clamp(c["speed"].get<double>(), 0.0, 100.0);
  return true;
}

nlohmann::json Playback::state(double now) const {
  return {{"t", at(now)}, {"begin", begin_}, {"end", end_}, {"paused", paused_}, {"speed", speed_}};
}

}  // namespace tiki::viewer
