// The viewer on a recorded match: the league's log (its vision rebuilt into world states by
// tiki-vision's and tiki-worldmodel's libraries, its referee packets by tiki-referee's, seen by one
// team as its live stack sees them) and, when given, tiki's topics file beside it (decisions, the
// searches' maps, ...). Read once at the start; snapshot(t) is what a live viewer would have shown
// at t: the newest sample of every topic up to t (per key for keyed topics).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tiki/common/physics.hpp"
#include "tiki/idl/topics.hpp"

namespace tiki::viewer {

class LogView {
 public:
  // Throws std::runtime_error when a file cannot be read as a log.
  LogView(const std::string& log, const std::string& topics_log, tiki_msg_TeamColor our_color,
          const Physics& physics);
  double begin() const { return begin_; }
  double end() const { return end_; }
  // The snapshot's "topics" and "age" at t, as ViewState::snapshot gives them live.
  nlohmann::json snapshot(double t) const;
  std::size_t samples() const { return samples_; }

 private:
  // By time; each sample kept as its JSON text (a match's world states as objects would take
  // gigabytes).
  using Series = std::vector<std::pair<double, std::string>>;
  void add(const std::string& topic, const nlohmann::json& sample, double t);

  std::map<std::string, Series> topics_;                       // topics with one sample
  std::map<std::string, std::map<std::string, Series>> keyed_;  // keyed topics, per key
  double begin_ = 0, end_ = 0;
  double last_world_ = -1e9;  // s, the last world state kept (at most kWorldRate a second)
  std::size_t samples_ = 0;
};

// The replay's clock: log time, from the log's beginning, running at `speed` times real time
// unless paused, kept within the log; a page pauses, plays, seeks and changes the speed.
class Playback {
 public:
  Playback(double begin, double end, double now) : begin_(begin), end_(end), t_(begin), wall_(now) {}
  double at(double now) const;
  // {"pause": bool, "t": log time, "speed": x (0..100)}, each optional; false for no object.
  bool control(const nlohmann::json& c, double now);
  // {"t", "begin", "end", "paused", "speed"}.
  nlohmann::json state(double now) const;

 private:
  double begin_, end_, t_, wall_;  // t_ at wall_ (host clock)
  double speed_ = 1;
  bool paused_ = false;
};

}  // namespace tiki::viewer
