#include "tiki/vision/clock_sync.hpp"

#include <cmath>

namespace tiki::vision {

double ClockSync::update(double t_sent, double t_received) {
  const double d = t_received - t_sent;
  if (!started_) {
    started_ = true;
    unix_ = std::abs(d) < kTrustWindow;
    offset_ = unix_ ? 0.0 : d;
    return offset_;
  }
  if (unix_) {
    if (std::abs(d) >= kTrustWindow) {  // the sender changed (e.g. a simulator took over)
      unix_ = false;
      offset_ = d;
      resyncs_++;
    }
    return offset_;
  }
  if (d < offset_) {
    offset_ = d;
  } else if (d > offset_ + kJump) {
    offset_ = d;
    resyncs_++;
  }
  return offset_;
}

}  // namespace tiki::vision
