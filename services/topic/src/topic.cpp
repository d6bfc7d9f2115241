#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "tiki/topic/cli.hpp"
#include "tiki/topic/rate.hpp"
#include "tiki/topic/topics.hpp"

namespace tiki::topic {

std::vector<std::string> topic_names() {
  std::vector<std::string> names;
  for_each_topic([&](const auto& t) { names.emplace_back(t.name); });
  return names;
}

std::string type_name(const dds_topic_descriptor_t* d) { return d->m_typename; }

namespace {
std::string ms(double s) { return fmt::format("{:g} ms", std::round(s * 1e4) / 10); }
}  // namespace

std::string qos_summary(const topics::Qos& q) {
  std::string s = q.reliability == topics::Reliability::Reliable ? "reliable" : "best-effort";
  s += q.durability == topics::Durability::TransientLocal ? ", transient-local" : ", volatile";
  s += fmt::format(", keep-last {}", q.depth);
  if (q.deadline_s > 0) s += ", deadline " + ms(q.deadline_s);
  if (q.ownership == topics::Ownership::Exclusive) s += ", exclusive";
  if (q.liveliness == topics::Liveliness::ManualByTopic) s += ", manual liveliness " + ms(q.lease_s);
  return s;
}

void RateWindow::add(double t) {
  if (first_ever_ < 0) first_ever_ = t;
  times_.push_back(t);
}

RateStats RateWindow::stats(double now) {
  while (!times_.empty() && times_.front() <= now - window_s_) times_.pop_front();
  RateStats s;
  s.samples = times_.size();
  if (first_ever_ < 0) return s;
  const bool full = now - first_ever_ >= window_s_;
  s.span_s = full ? window_s_ : now - first_ever_;
  if (full) s.rate_hz = static_cast<double>(s.samples) / window_s_;
  else if (s.samples >= 2 && s.span_s > 0) s.rate_hz = static_cast<double>(s.samples - 1) / s.span_s;
  for (std::size_t i = 1; i < times_.size(); ++i) {
    const double d = times_[i] - times_[i - 1];
    if (i == 1 || d < s.min_interval_s) s.min_interval_s = d;
    if (i == 1 || d > s.max_interval_s) s.max_interval_s = d;
  }
  return s;
}

std::string describe(const std::string& topic, const RateStats& s, double window_s,
                     std::uint32_t writers) {
  const std::string w = fmt::format("{} writer{}", writers, writers == 1 ? "" : "s");
  if (s.samples == 0) return fmt::format("{}: no samples in the last {:g} s, {}", topic, window_s, w);
  std::string line = fmt::format("{}: {:.1f} Hz over {:.1f} s ({} samples)", topic, s.rate_hz,
                                 s.span_s, s.samples);
  if (s.samples >= 2) {
    line += fmt::format(", interval min {:.1f} ms max {:.1f} ms", s.min_interval_s * 1e3,
                        s.max_interval_s * 1e3);
  }
  return line + ", " + w;
}

CommandLine split_command_line(int argc, const char* const* argv, const std::set<std::string>& bool_flags) {
  CommandLine c;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      c.help = true;
    } else if (a.rfind("--", 0) == 0 && a.size() > 2) {
      c.flags.push_back(a);
      std::string key = a.substr(2);
      std::replace(key.begin(), key.end(), '-', '_');
      if (a.find('=') == std::string::npos && !bool_flags.contains(key) && i + 1 < argc &&
          std::string(argv[i + 1]).rfind("--", 0) != 0) {
        c.flags.emplace_back(argv[++i]);
      }
    } else {
      c.words.push_back(a);
    }
  }
  return c;
}

}  // namespace tiki::topic
