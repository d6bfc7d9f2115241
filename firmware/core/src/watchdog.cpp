#include "tiki/fw/watchdog.hpp"

#include <cmath>

namespace tiki::fw {

Watchdog::Watchdog(const WatchdogConfig& c, float dt_s)
    : c_(c), dt_(dt_s), cos_tip_(std::cos(c.tip_angle_rad)) {}

Fault Watchdog::step(bool has_accel, float ax, float ay, float az, bool values_finite) {
  bool finite = values_finite;
  if (has_accel) {
    if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(az)) {
      finite = false;
    } else {
      const float norm = std::sqrt(ax * ax + ay * ay + az * az);
      // Free fall or a hard hit (norm near 0) says nothing about tilt: keep the last verdict.
      if (norm > 2.0F) tilted_ = az < cos_tip_ * norm;
    }
  }
  tilted_s_ = tilted_ ? tilted_s_ + dt_ : 0.0F;
  if (!finite) {
    fault_ = Fault::NotFinite;
    clear_s_ = 0;
  } else if (tilted_s_ >= c_.tip_s) {
    if (fault_ == Fault::None) fault_ = Fault::Tipped;
    clear_s_ = 0;
  } else if (fault_ != Fault::None && !tilted_) {
    clear_s_ += dt_;
    if (clear_s_ >= c_.recover_s) fault_ = Fault::None;
  }
  return fault_;
}

}  // namespace tiki::fw
