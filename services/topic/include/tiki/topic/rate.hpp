// The arrival rate of a topic over a sliding window (tiki-topic hz).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace tiki::topic {

struct RateStats {
  std::size_t samples = 0;    // in the window
  double span_s = 0;          // the part of the window that was measured
  double rate_hz = 0;         // 0 with fewer than two samples
  double min_interval_s = 0;  // between consecutive samples in the window
  double max_interval_s = 0;
};

class RateWindow {
 public:
  explicit RateWindow(double window_s) : window_s_(window_s) {}
  // One sample arrived at t (steady seconds, not decreasing).
  void add(double t);
  // The samples of (now - window, now]. Once the window is full the rate is count / window, so a
  // writer that stops shows a falling rate; before that, it is measured from the first sample on.
  RateStats stats(double now);

 private:
  double window_s_;
  std::deque<double> times_;
  double first_ever_ = -1;
};

// "100.0 Hz over 10.0 s (1001 samples), interval min 9.1 ms max 11.2 ms, 1 writer".
std::string describe(const std::string& topic, const RateStats& s, double window_s,
                     std::uint32_t writers);

}  // namespace tiki::topic
