#include "tiki/worldmodel/chip.hpp"

#include <cmath>

#include "tiki/model/ball_chip.hpp"
#include "tiki/model/ball_flat.hpp"

namespace tiki::worldmodel {

Vec2 apparent(const Observation& o, Vec2 p, double z) {
  if (!o.has_camera || o.z > 0 || z <= 0 || o.camera_height <= z) return p;
  return o.camera + (p - o.camera) * (o.camera_height / (o.camera_height - z));
}

namespace {

double residual2(const Observation& o, Vec2 p, double z) {
  double r = (apparent(o, p, z) - o.seen).norm2();
  if (o.z > 0) r += (o.z - z) * (o.z - z);
  return r;
}

// Least squares over a box of (direction, speed_xy, speed_z), coarse to fine: a grid, then finer
// grids around the best point so far.
constexpr int kRounds = 6;  // a coarse grid, then 5 halvings of the step: about 3,600 costs

template <class Cost>
void search(Cost cost, double d0, double d_span, double v_lo, double v_hi, double z_lo, double z_hi,
            double& best, double& bd, double& bv, double& bz) {
  double dd = d_span / 4, dv = (v_hi - v_lo) / 12, dz = z_hi > z_lo ? (z_hi - z_lo) / 9 : 0;
  double cd = d0, cv = 0.5 * (v_lo + v_hi), cz = 0.5 * (z_lo + z_hi);
  double sd = d_span, sv = 0.5 * (v_hi - v_lo), sz = 0.5 * (z_hi - z_lo);
  best = 1e18;
  for (int round = 0; round < kRounds; ++round) {
    for (double d = cd - sd; d <= cd + sd + 1e-12; d += dd) {
      for (double v = std::max(v_lo, cv - sv); v <= std::min(v_hi, cv + sv) + 1e-12; v += dv) {
        for (double z = std::max(z_lo, cz - sz); z <= std::min(z_hi, cz + sz) + 1e-12;
             z += dz > 0 ? dz : 1.0) {
          const double c = cost(d, v, z);
          if (c < best) best = c, bd = d, bv = v, bz = z;
        }
      }
    }
    cd = bd, cv = bv, cz = bz;
    sd = 2 * dd, sv = 2 * dv, sz = 2 * dz;
    dd /= 2, dv /= 2, dz /= 2;
  }
}

}  // namespace

KickFit fit_kick(const std::vector<Observation>& obs, double t0, Vec2 p0, const model::BallParams& ball,
                 double sigma) {
  KickFit fit;
  if (obs.size() < 3) return fit;
  const double dir0 = (obs.back().seen - p0).angle();
  const double n = static_cast<double>(obs.size());
  // Ground: a flat kick of some speed in about the seen direction.
  double best_g = 0, d = 0, v = 0, unused = 0;
  search(
      [&](double dir, double speed, double) {
        const auto f = model::FlatBall::kick(ball, p0, speed, dir);
        double r = 0;
        for (const auto& o : obs) r += residual2(o, f.position(o.t - t0), 0.0);
        return r;
      },
      dir0, 0.1, 0.3, 8.0, 0.0, 0.0, best_g, d, v, unused);
  fit.rms_ground = std::sqrt(best_g / n);
  fit.speed_xy = v;
  fit.direction = d;
  // Chip: the first flight, seen through each detection's camera (a ball in the air seems further
  // from the camera, so the seen direction may be off by a lot). Its horizontal speed is searched
  // up to the ball's speed limit, its vertical speed from 0.3 to 5 m/s (a chip up to about 1.3 m).
  double best_c = 0, cd = 0, cv = 0, cz = 0;
  search(
      [&](double dir, double speed, double vz) {
        const Vec2 u{std::cos(dir), std::sin(dir)};
        double r = 0;
        for (const auto& o : obs) {
          const double tau = o.t - t0;
          const double z = std::max(0.0, vz * tau - 0.5 * ball.gravity * tau * tau);
          r += residual2(o, p0 + u * (speed * tau), z);
        }
        return r;
      },
      dir0, 0.5, 0.3, ball.max_speed, 0.3, 5.0, best_c, cd, cv, cz);
  fit.rms_chip = std::sqrt(best_c / n);
  // Only the flight explains it: the ground fit is off by more than the noise allows.
  if (fit.rms_ground > 3 * sigma && fit.rms_chip < 0.5 * fit.rms_ground) {
    fit.chip = true;
    fit.speed_xy = cv;
    fit.speed_z = cz;
    fit.direction = cd;
  }
  return fit;
}

}  // namespace tiki::worldmodel
