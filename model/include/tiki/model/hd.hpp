// Marks functions usable both on the host and inside CUDA kernels.
#pragma once

#if defined(__CUDACC__)
#define TIKI_HD __host__ __device__
#else
#define TIKI_HD
#endif
