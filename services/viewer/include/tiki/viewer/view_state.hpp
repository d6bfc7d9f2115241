// What the web page shows: the newest sample of every topic the viewer reads, as JSON (keyed
// topics per key: a process's status per instance, a search's map per shard, an intent or a
// skill's state per robot), and what each page says it drew. Fed by the DDS loop, read by the
// HTTP server's threads.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace tiki::viewer {

class ViewState {
 public:
  // A sample of topic received at t (s).
  void on(const std::string& topic, const nlohmann::json& sample, double t);
  // {"t", "updates", "topics": {name: sample, or {key: sample} for a keyed topic}, "age": {name: s}}.
  // A page asking for it counts as watching.
  nlohmann::json snapshot(double now);
  std::string snapshot_text(double now) { return snapshot(now).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }
  // A page's report of what it drew ({"page": id, "fps", "frame_id", "robots": [...], ...}); a
  // report that is no object, or has no page id, is refused (false).
  bool report(const nlohmann::json& r, double t);
  // Every page heard from in the last `within` seconds.
  nlohmann::json pages(double now, double within = 2.0) const;
  std::uint64_t updates() const;
  // Whether a sample of topic is worth converting: the streams only while a page watched in the
  // last `within` seconds (nobody watching costs nothing), the rare state topics always.
  bool wanted(const std::string& topic, double now, double within = 2.0) const;

  // The key a sample is kept under: "" for a topic with one sample, else the value of its key
  // field (instance, shard or robot id); nothing when a keyed topic's sample lacks it.
  static std::optional<std::string> sample_key(const std::string& topic, const nlohmann::json& sample);

 private:
  mutable std::mutex m_;
  nlohmann::json topics_ = nlohmann::json::object();
  std::map<std::string, double> t_;
  std::map<std::string, std::pair<nlohmann::json, double>> pages_;
  std::uint64_t updates_ = 0;
  double watched_ = -1e9;  // s, the last snapshot asked for
};

}  // namespace tiki::viewer
