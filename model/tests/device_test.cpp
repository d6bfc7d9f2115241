// model/ built by nvcc computes what the g++ build computes (host side always; on the GPU when one
// is present).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "device_build.hpp"

using tiki::model_check::sbip_flat_case;

TEST(ModelOnCuda, NvccBuildAgreesWithGxx) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> x(-4, 4), a(-3, 3), v(1, 6.5f);
  std::vector<float> scenes, want;
  for (int i = 0; i < 2000; ++i) {
    const float s[4] = {x(rng), x(rng) * 0.8f, v(rng), a(rng)};
    scenes.insert(scenes.end(), s, s + 4);
    want.push_back(sbip_flat_case(s[0], s[1], s[2], s[3]));
    EXPECT_NEAR(tiki::model_check::sbip_flat_nvcc_host(s[0], s[1], s[2], s[3]), want.back(), 1e-3) << i;
  }
  if (!tiki::model_check::gpu_present()) {
    std::printf("no GPU here: the kernel was built, not run\n");
    return;
  }
  std::vector<float> got(want.size());
  ASSERT_TRUE(tiki::model_check::sbip_flat_on_gpu(scenes.data(), got.data(), static_cast<int>(got.size())));
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 2e-3) << i;
}
