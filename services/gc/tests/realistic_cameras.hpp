// tiki-sim's cameras as the Realistic profile sets them (deploy/config/realism/Realistic.yaml; the
// delays and losses aside): what the referee's view through the cameras is tested against.
#pragma once

#include "tiki/sim/vision.hpp"

namespace tiki::gc::testing {

inline sim::VisionConfig realistic_cameras() {
  sim::VisionConfig v;
  v.position_noise = 0.0014;
  v.orientation_noise = 0.01;
  v.missed_detection = 0.02;
  v.missed_ball = 0.03;
  v.camera_offset = 0.02;
  v.overlap = 1.0;
  v.ball_occlusion = true;
  v.false_balls_per_robot_s = 0.05;
  return v;
}

}  // namespace tiki::gc::testing
