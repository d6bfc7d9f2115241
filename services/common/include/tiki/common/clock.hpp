// The one clock every tiki process stamps its messages with: seconds since the Unix epoch, as a
// double, from CLOCK_REALTIME (shared by processes on one host; venues sync hosts with NTP/PTP).
#pragma once

#include <chrono>

namespace tiki {

inline double now_s() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

// For measuring intervals: never jumps.
inline double steady_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace tiki
