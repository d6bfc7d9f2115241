// Maps a vision sender's time stamps onto this host's clock. Real SSL-Vision sends Unix time (trusted
// as is when it is within a second of ours: hosts at a venue are synchronised); grSim sends seconds
// since its own start, so an offset is learnt from the lowest-latency packets and kept stable: it
// only moves down (a packet that arrived faster) or re-syncs on a jump (sender restarted).
#pragma once

#include <cstdint>

namespace tiki::vision {

class ClockSync {
 public:
  // t_sent: the sender's send time; t_received: ours. Returns the offset to add to sender times.
  double update(double t_sent, double t_received);
  double offset() const { return offset_; }
  bool synced_to_unix() const { return unix_; }
  std::uint64_t resyncs() const { return resyncs_; }

  static constexpr double kTrustWindow = 1.0;   // s: a sender this close to our clock is Unix time
  static constexpr double kJump = 0.5;          // s: a later packet this much slower is a jump

 private:
  bool started_ = false;
  bool unix_ = false;
  double offset_ = 0;
  std::uint64_t resyncs_ = 0;
};

}  // namespace tiki::vision
