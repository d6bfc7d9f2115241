#include "tiki/fw/kinematics.hpp"

#include <cmath>

namespace tiki::fw {

Omni4::Omni4(const OmniGeometry& g) {
  if (!(g.wheel_radius_m > 0) || !(g.wheel_distance_m > 0)) return;
  for (int i = 0; i < hal::kWheels; ++i) {
    m_[i][0] = -std::sin(g.angle_rad[i]) / g.wheel_radius_m;
    m_[i][1] = std::cos(g.angle_rad[i]) / g.wheel_radius_m;
    m_[i][2] = g.wheel_distance_m / g.wheel_radius_m;
  }
  // a = m^T m (3x3, symmetric), inverted by cofactors.
  float a[3][3] = {};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      for (int i = 0; i < hal::kWheels; ++i) a[r][c] += m_[i][r] * m_[i][c];
    }
  }
  const float c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const float c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const float c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const float det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  float trace = a[0][0] + a[1][1] + a[2][2];
  if (!(std::fabs(det) > 1e-6F * trace * trace * trace)) return;
  float inv[3][3];
  inv[0][0] = c00 / det;
  inv[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
  inv[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
  inv[1][0] = c01 / det;
  inv[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
  inv[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
  inv[2][0] = c02 / det;
  inv[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
  inv[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
  for (int r = 0; r < 3; ++r) {
    for (int i = 0; i < hal::kWheels; ++i) {
      float s = 0;
      for (int k = 0; k < 3; ++k) s += inv[r][k] * m_[i][k];
      pinv_[r][i] = s;
    }
  }
  valid_ = true;
}

WheelSpeeds Omni4::inverse(const BodyVelocity& v) const {
  WheelSpeeds w;
  for (int i = 0; i < hal::kWheels; ++i) {
    w.radps[i] = m_[i][0] * v.forward_mps + m_[i][1] * v.left_mps + m_[i][2] * v.turn_radps;
  }
  return w;
}

BodyVelocity Omni4::forward(const WheelSpeeds& w) const {
  float out[3] = {};
  for (int r = 0; r < 3; ++r) {
    for (int i = 0; i < hal::kWheels; ++i) out[r] += pinv_[r][i] * w.radps[i];
  }
  return {out[0], out[1], out[2]};
}

}  // namespace tiki::fw
