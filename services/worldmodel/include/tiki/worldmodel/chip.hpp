// Chip detection: after a kick, the ball's first detections are fitted two ways — a ground ball
// (model/'s two-phase motion) and a chip (a flight under gravity, seen through the camera that
// reports it: SSL-Vision projects a ball in the air onto the ground, away from the camera) — and a
// chip is declared when only the flight explains them. A vision that reports the height
// (simulators) is fitted on it directly.
#pragma once

#include <vector>

#include "tiki/model/ball.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::worldmodel {

using model::Vec2;

struct Observation {
  double t;            // capture time
  Vec2 seen;           // m, where the vision put the ball on the ground plane
  double z = 0;        // m, height when the vision reports one (0: not reported)
  bool has_camera = false;
  Vec2 camera;         // m, the camera's position over the field ...
  double camera_height = 0;  // ... and its height
};

// Where the vision would put a ball at (p, z) for this observation: on the ground plane along its
// camera's ray (as it is when the vision reports the height itself or the camera is not known).
Vec2 apparent(const Observation& o, Vec2 p, double z);

struct KickFit {
  bool chip = false;
  double speed_xy = 0;    // m/s after the kick
  double speed_z = 0;     // m/s upwards (chip)
  double direction = 0;   // rad
  double rms_ground = 0;  // m, residual of the ground-ball fit
  double rms_chip = 0;    // m, residual of the chip fit
};

// obs: detections after a kick at (t0, p0). sigma: the vision's position noise.
KickFit fit_kick(const std::vector<Observation>& obs, double t0, Vec2 p0, const model::BallParams& ball,
                 double sigma);

}  // namespace tiki::worldmodel
