// Maps a vision sender's time stamps onto this host's clock. Senders differ: SSL-Vision and the
// ER-Force simulator send Unix time, grSim its simulation time since start, which runs at about
// 0.98 of ours. The model: host = sender + offset + (rate - 1) (sender - ref), fitted robustly
// (Theil-Sen) to the fastest packet of each bin of sender time over a sliding window, so a late
// packet changes nothing and a clock of another rate is followed. A sender that agrees with our
// clock to within kSynced is taken as it is (hosts at a venue are synchronised). Packets far off
// the model are set aside; when they go on for kConfirm of sender time, the clock jumped (a
// simulator restarted) and the model starts again. Bounded: rate within [kMinRate, kMaxRate],
// kBins bins kept.
#pragma once

#include <cstdint>
#include <deque>

namespace tiki::vision {

class ClockSync {
 public:
  // t_sent: the sender's send time; t_received: ours.
  void update(double t_sent, double t_received);
  // A sender time on our clock (the model as of the last update).
  double to_host(double t_sender) const;
  // One packet's capture and send times on our clock: sent at most kMaxLatency before it
  // arrived and never after, the capture before it by the sender's difference.
  struct Mapped {
    double t_capture, t_sent;
  };
  Mapped map(double t_capture, double t_sent, double t_received) const;
  // Our clock minus the sender's at the newest packet, and our seconds per sender second.
  double offset() const;
  double rate() const { return synced_ ? 1.0 : 1.0 + slope_; }
  bool synced_to_unix() const { return synced_; }
  std::uint64_t resyncs() const { return resyncs_; }
  std::uint64_t set_aside() const { return set_aside_; }  // packets far off the model, not fitted

  static constexpr double kBin = 0.1;        // s of sender time per bin
  static constexpr std::size_t kBins = 20;   // the window: 2 s
  static constexpr double kJump = 0.05;      // s off the model: set aside
  static constexpr double kConfirm = 0.1;    // s of sender time set aside in a row: a jump
  static constexpr double kSynced = 0.005;   // s: a sender this close to our clock is Unix time
  static constexpr double kMinRate = 0.5, kMaxRate = 2.0;
  static constexpr double kMaxLatency = 1.0;  // s

 private:
  struct Bin {
    std::int64_t key;
    double s;  // sender time of the bin's fastest packet
    double d;  // its receive time minus sender time
  };
  void restart(double s, double d);
  void add(double s, double d);
  void fit();
  double model_d(double s) const { return d_ref_ + slope_ * (s - s_ref_); }

  bool started_ = false;
  double s_origin_ = 0;  // bin 0 starts here
  std::deque<Bin> bins_;
  double s_ref_ = 0, d_ref_ = 0, slope_ = 0;
  bool synced_ = false;
  double s_newest_ = 0;
  int aside_sign_ = 0;       // sign of the run of set-aside packets, 0: none
  double aside_since_ = 0;   // sender time of the run's first packet
  std::uint64_t resyncs_ = 0, set_aside_ = 0;
};

}  // namespace tiki::vision
