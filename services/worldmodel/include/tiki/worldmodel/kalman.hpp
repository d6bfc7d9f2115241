// A linear Kalman filter over Eigen's fixed-size matrices: N states, M measured. The motion models
// (robot_track.cpp, ball_track.cpp) move the mean themselves (a set point, the ball's two phases)
// and give the step's Jacobian F and process noise Q; the caller computes the innovation, so that
// an angle's can be wrapped.
#pragma once

#include <Eigen/Dense>

namespace tiki::worldmodel {

template <int N, int M>
struct Kalman {
  using State = Eigen::Matrix<double, N, 1>;
  using Cov = Eigen::Matrix<double, N, N>;
  using Meas = Eigen::Matrix<double, M, 1>;
  using MeasCov = Eigen::Matrix<double, M, M>;
  using Obs = Eigen::Matrix<double, M, N>;

  State x = State::Zero();
  Cov P = Cov::Identity();

  // The mean has been moved already; the covariance follows the linearised step.
  void propagate(const Cov& F, const Cov& Q) { P = F * P * F.transpose() + Q; }
  // Normalised squared innovation (chi-square with M degrees of freedom).
  double nis(const Meas& y, const Obs& H, const MeasCov& R) const {
    const MeasCov S = H * P * H.transpose() + R;
    return y.dot(S.ldlt().solve(y));
  }
  void update(const Meas& y, const Obs& H, const MeasCov& R) {
    const MeasCov S = H * P * H.transpose() + R;
    const Eigen::Matrix<double, N, M> K = P * H.transpose() * S.inverse();
    x += K * y;
    // Joseph form: stays symmetric and positive through many small-noise updates.
    const Cov I_KH = Cov::Identity() - K * H;
    P = I_KH * P * I_KH.transpose() + K * R * K.transpose();
  }
};

// Process noise of a constant-velocity step of dt under white acceleration of sigma_a, for one
// axis: position i and velocity j of the state.
template <int N>
void add_white_accel(Eigen::Matrix<double, N, N>& Q, int i, int j, double dt, double sigma_a) {
  const double q = sigma_a * sigma_a, dt2 = dt * dt;
  Q(i, i) += q * dt2 * dt2 / 4;
  Q(i, j) += q * dt2 * dt / 2;
  Q(j, i) += q * dt2 * dt / 2;
  Q(j, j) += q * dt2;
}

}  // namespace tiki::worldmodel
