// A ball in the air: an extended Kalman filter on [x, y, z, vx, vy, vz] under gravity. Each
// detection is seen through its camera (SSL-Vision puts a ball in the air on the ground plane
// along the camera's ray) or, when the vision reports the height (simulators), measured directly.
// At each landing the ball keeps the ball model's share of its speeds; once a hop would be lower
// than chip_min_hop_height the ball rolls, and the flight has landed.
#pragma once

#include "tiki/model/ball.hpp"
#include "tiki/model/vec2.hpp"
#include "tiki/worldmodel/chip.hpp"
#include "tiki/worldmodel/filter_settings.hpp"
#include "tiki/worldmodel/kalman.hpp"

namespace tiki::worldmodel {

struct Flight {
  Vec2 pos, vel;  // m, m/s on the ground plane
  double z = 0, vz = 0;
  bool landed = false;
};

class FlightFilter {
 public:
  // [x, y, z] measured: the height's row carries no information when the vision does not report it.
  using KF = Kalman<6, 3>;
  // A chip from (p0, t0) with the fit's speeds and direction.
  FlightFilter(Vec2 p0, double t0, const KickFit& fit);

  double t() const { return t_; }
  Flight state() const;
  // The state at t_to (>= t()) without changing the filter.
  Flight at(double t_to, const model::BallParams& ball, const FilterSettings& s) const;
  void predict_to(double t_to, const model::BallParams& ball, const FilterSettings& s);
  // After predict_to(o.t): the detection's NIS and the fusing of it.
  double nis(const Observation& o, const FilterSettings& s) const;
  void update(const Observation& o, const FilterSettings& s);

 private:
  struct Linear {  // the measurement linearised at the current state
    KF::Meas y;
    KF::Obs H;
    KF::MeasCov R;
  };
  Linear linearise(const Observation& o, const FilterSettings& s) const;
  static void step(KF& kf, int& hops, bool& landed, double dt, const model::BallParams& ball,
                   const FilterSettings& s);

  KF kf_;
  double t_;
  int hops_ = 0;  // landings so far
  bool landed_ = false;
};

}  // namespace tiki::worldmodel
