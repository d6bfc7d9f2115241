# gpu_search/: the paper's DPPS (pass search) with a serial reference, an exact CPU backend and the
# GPU backend (CUDA where nvcc is found; its stages emulated on the host always); make_backend picks.
add_library(tiki_gpu_search STATIC src/backend.cpp src/check_input.cpp src/scoring.cpp src/reference.cpp src/cpu_backend.cpp
            src/shot_search.cpp src/running_points.cpp src/zones.cpp
            src/gpu/dpps_host.cpp src/gpu/emulated_backend.cpp)
target_include_directories(tiki_gpu_search PUBLIC include)
target_link_libraries(tiki_gpu_search PUBLIC tiki::model PRIVATE spdlog::spdlog Threads::Threads)
tiki_warnings(tiki_gpu_search)
# The CUDA backend where nvcc is found (make_backend still falls back to the CPU without a GPU).
# model/ is C++17 inside, so nvcc builds the kernels as C++17; the Backend around them is C++20.
if(TIKI_HAVE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  target_sources(tiki_gpu_search PRIVATE src/gpu/cuda_backend.cu src/gpu/cuda_backend.cpp)
  target_link_libraries(tiki_gpu_search PRIVATE CUDA::cudart)
  target_compile_definitions(tiki_gpu_search PUBLIC TIKI_GPU_SEARCH_CUDA)
  set_target_properties(tiki_gpu_search PROPERTIES CUDA_STANDARD 17)
  target_compile_options(tiki_gpu_search PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -Xcompiler=-Wall,-Wextra,-Wshadow>)
endif()
# The tables' loops vectorise at -O3 (sqrt without errno, selects without traps; AVX2 clones
# chosen at load where the CPU has it; their `omp simd` marks, without OpenMP's runtime, let GCC
# if-convert model/'s closed forms).
set_source_files_properties(src/cpu_backend.cpp PROPERTIES COMPILE_OPTIONS
                            "-O3;-fno-math-errno;-fno-trapping-math;-fopenmp-simd")
add_library(tiki::gpu_search ALIAS tiki_gpu_search)

tiki_test(gpu_search_test SOURCES tests/pass_search_test.cpp LIBS tiki::gpu_search TIMEOUT 900)
tiki_test(gpu_search_gpu_test SOURCES tests/gpu_emulated_test.cpp tests/shot_run_gpu_test.cpp LIBS tiki::gpu_search
          TIMEOUT 600)
tiki_test(gpu_search_shot_test SOURCES tests/shot_search_test.cpp tests/running_points_test.cpp tests/zones_test.cpp
          tests/scoring_test.cpp
          LIBS tiki::gpu_search)

# Speed: a program, not a test.
add_executable(gpu_search_bench bench/pass_search_bench.cpp)
target_link_libraries(gpu_search_bench PRIVATE tiki::gpu_search)
tiki_warnings(gpu_search_bench)
