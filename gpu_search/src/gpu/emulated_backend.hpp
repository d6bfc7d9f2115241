// The GPU backend's stages run on the host, in plain loops (dpps_steps.hpp): the same item
// functions in the same order as the CUDA kernels, so that every machine tests the GPU's logic.
#pragma once

#include <memory>

#include "tiki/gpu_search/pass_search.hpp"

namespace tiki::gpu_search::detail {

// Name "gpu-emulated"; one thread; honours want_cells as the CUDA backend does.
std::unique_ptr<Backend> make_emulated_gpu_backend();

}  // namespace tiki::gpu_search::detail
