// A constant-velocity Kalman filter on one coordinate (position and velocity), with white
// acceleration noise. Robots use three (x, y, orientation: that one wraps), the ball two.
#pragma once

#include <cmath>

namespace tiki::worldmodel {

struct Kalman1D {
  double p = 0, v = 0;               // state: position, velocity
  double pp = 1, pv = 0, vv = 1;     // covariance [[pp, pv], [pv, vv]]
  bool wraps = false;                // an angle: innovations are wrapped into [-pi, pi]

  void reset(double pos, double vel, double sigma_p, double sigma_v) {
    p = pos;
    v = vel;
    pp = sigma_p * sigma_p;
    pv = 0;
    vv = sigma_v * sigma_v;
  }
  // Moves the state dt seconds ahead (dt >= 0) with acceleration noise sigma_a (m/s^2 or rad/s^2),
  // plus a known acceleration accel over the step.
  void predict(double dt, double sigma_a, double accel = 0) {
    p += v * dt + 0.5 * accel * dt * dt;
    v += accel * dt;
    if (wraps) p = std::remainder(p, 2 * M_PI);
    const double q = sigma_a * sigma_a;
    const double dt2 = dt * dt;
    const double npp = pp + 2 * dt * pv + dt2 * vv + q * dt2 * dt2 / 4;
    const double npv = pv + dt * vv + q * dt2 * dt / 2;
    vv += q * dt2;
    pp = npp;
    pv = npv;
  }
  double innovation(double z) const {
    const double y = z - p;
    return wraps ? std::remainder(y, 2 * M_PI) : y;
  }
  // Normalised squared innovation of a measurement with noise sigma_z (chi-square, 1 dof).
  double nis(double z, double sigma_z) const {
    const double y = innovation(z);
    return y * y / (pp + sigma_z * sigma_z);
  }
  void update(double z, double sigma_z) {
    const double y = innovation(z);
    const double s = pp + sigma_z * sigma_z;
    const double kp = pp / s, kv = pv / s;
    p += kp * y;
    v += kv * y;
    if (wraps) p = std::remainder(p, 2 * M_PI);
    const double npp = (1 - kp) * pp;
    const double npv = (1 - kp) * pv;
    vv -= kv * pv;
    pp = npp;
    pv = npv;
  }
  // The state dt seconds ahead without changing the filter.
  double position_at(double dt, double accel = 0) const {
    const double x = p + v * dt + 0.5 * accel * dt * dt;
    return wraps ? std::remainder(x, 2 * M_PI) : x;
  }
};

}  // namespace tiki::worldmodel
