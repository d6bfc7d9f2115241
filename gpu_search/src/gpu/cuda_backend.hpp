// The CUDA backend (built only where nvcc is found: TIKI_GPU_SEARCH_CUDA).
#pragma once

#include <memory>
#include <string>

#include "tiki/gpu_search/pass_search.hpp"

namespace tiki::gpu_search {

// nullptr and why_not (e.g. "no GPU present (cudaGetDeviceCount: ...)") when no GPU can be used.
std::unique_ptr<Backend> make_cuda_backend(std::string& why_not);

}  // namespace tiki::gpu_search
