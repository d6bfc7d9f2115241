// Entry points of device_build.cu, callable from g++-built tests.
#pragma once

namespace tiki::model_check {

// SBIP of a robot standing at (rx, ry) against a flat kick from the origin, as nvcc compiles it
// for the host; -1 when there is no interception.
float sbip_flat_nvcc_host(float rx, float ry, float speed, float angle);
bool gpu_present();
// The same on the GPU for n scenes of (rx, ry, speed, angle); false when it could not run.
bool sbip_flat_on_gpu(const float* scenes, float* out, int n);

}  // namespace tiki::model_check
