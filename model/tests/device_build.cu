// model/ compiled by nvcc: a kernel that runs SBIP on the GPU (built for the configured
// architectures, proving the headers are device code), and the same functions on the host side of
// nvcc, which the host test compares with the g++ build.
#include "device_build.hpp"

namespace {

__global__ void sbip_kernel(const float* in, float* out, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  out[i] = tiki::model_check::sbip_flat_case(in[4 * i], in[4 * i + 1], in[4 * i + 2], in[4 * i + 3]);
}

}  // namespace

namespace tiki::model_check {

float sbip_flat_nvcc_host(float rx, float ry, float speed, float angle) {
  return sbip_flat_case(rx, ry, speed, angle);
}

bool gpu_present() {
  int n = 0;
  return cudaGetDeviceCount(&n) == cudaSuccess && n > 0;
}

bool sbip_flat_on_gpu(const float* scenes, float* out, int n) {
  float *d_in = nullptr, *d_out = nullptr;
  if (cudaMalloc(&d_in, sizeof(float) * 4 * n) != cudaSuccess) return false;
  if (cudaMalloc(&d_out, sizeof(float) * n) != cudaSuccess) {
    cudaFree(d_in);
    return false;
  }
  cudaMemcpy(d_in, scenes, sizeof(float) * 4 * n, cudaMemcpyHostToDevice);
  sbip_kernel<<<(n + 127) / 128, 128>>>(d_in, d_out, n);
  const bool ok = cudaMemcpy(out, d_out, sizeof(float) * n, cudaMemcpyDeviceToHost) == cudaSuccess;
  cudaFree(d_in);
  cudaFree(d_out);
  return ok;
}

}  // namespace tiki::model_check
