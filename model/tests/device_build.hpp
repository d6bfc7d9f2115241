// Entry points of device_build.cu, callable from g++-built tests, and the case both builds run.
#pragma once

#include "tiki/model/sbip.hpp"

namespace tiki::model_check {

namespace {  // internal linkage: each compiler's build keeps its own copy, which the test compares
// SBIP of a robot standing at (rx, ry) against a flat kick from the origin; -1 when there is no
// interception.
TIKI_HD inline float sbip_flat_case(float rx, float ry, float speed, float angle) {
  using namespace tiki::model;
  const BallParamsF b;
  InterceptorT<float> r;
  r.pos = {rx, ry};
  const auto res = sbip(FlatBallF::kick(b, {0.0f, 0.0f}, speed, angle), b, r, SbipLimitsT<float>{});
  return res.found ? res.t : -1.0f;
}
}  // namespace

// sbip_flat_case as nvcc compiles it for the host.
float sbip_flat_nvcc_host(float rx, float ry, float speed, float angle);
bool gpu_present();
// The same on the GPU for n scenes of (rx, ry, speed, angle); false when it could not run.
bool sbip_flat_on_gpu(const float* scenes, float* out, int n);

}  // namespace tiki::model_check
