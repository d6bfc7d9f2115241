// Kinematics of a four-wheel omni robot. Wheel i sits at angle angle_rad[i] (counter-clockwise
// from the robot's forward axis) at distance wheel_distance_m from the centre; its rolling
// direction is tangential, so a positive wheel speed turns the robot counter-clockwise.
//   wheel surface speed v_i = -sin(a_i) * forward + cos(a_i) * left + R * turn,  w_i = v_i / r
// Forward kinematics is the least-squares inverse of that (4 wheels, 3 unknowns): it averages
// out the wheels' disagreement (slip, encoder noise).
#pragma once

#include "tiki/fw/hal/hal.hpp"

namespace tiki::fw {

struct BodyVelocity {
  float forward_mps = 0;
  float left_mps = 0;
  float turn_radps = 0;
};

struct WheelSpeeds {
  float radps[hal::kWheels] = {};
};

struct OmniGeometry {
  float angle_rad[hal::kWheels] = {1.0471976F, 2.3561945F, 3.9269908F, 5.2359878F};  // 60 135 225 300 deg
  float wheel_radius_m = 0.028F;
  float wheel_distance_m = 0.079F;
};

class Omni4 {
 public:
  explicit Omni4(const OmniGeometry& g);
  // False when the geometry cannot be inverted (radius or distance not positive, wheels placed
  // so that some motion moves no wheel): the robot then refuses to drive.
  bool valid() const { return valid_; }
  WheelSpeeds inverse(const BodyVelocity& v) const;
  BodyVelocity forward(const WheelSpeeds& w) const;

 private:
  float m_[hal::kWheels][3] = {};     // wheel speeds = m_ * (forward, left, turn)
  float pinv_[3][hal::kWheels] = {};  // (m^T m)^-1 m^T
  bool valid_ = false;
};

}  // namespace tiki::fw
