// Trips on a robot that tipped over (gravity no longer along its z axis for a while) and on a
// value that is not finite anywhere in the control path (a broken sensor or a bug: never drive on
// NaN). A tripped watchdog holds until the cause has been gone for recover_s.
#pragma once

#include "tiki/protocol/frame.hpp"

namespace tiki::fw {

using protocol::Fault;

struct WatchdogConfig {
  float tip_angle_rad = 0.7854F;  // 45 degrees from upright
  float tip_s = 0.1F;             // tilted this long (not one bump)
  float recover_s = 1.0F;         // upright and finite this long before driving again
};

class Watchdog {
 public:
  Watchdog(const WatchdogConfig& c, float dt_s);
  // has_accel false: no reading this tick (the tipping check holds its state).
  Fault step(bool has_accel, float ax, float ay, float az, bool values_finite);
  Fault fault() const { return fault_; }
  bool tripped() const { return fault_ != Fault::None; }

 private:
  WatchdogConfig c_;
  float dt_;
  float cos_tip_;
  float tilted_s_ = 0;
  float clear_s_ = 0;
  bool tilted_ = false;
  Fault fault_ = Fault::None;
};

}  // namespace tiki::fw
