# model/: the game's physics, header-only, usable on the host and on the GPU.
add_library(tiki_model INTERFACE)
target_include_directories(tiki_model INTERFACE include)
add_library(tiki::model ALIAS tiki_model)

tiki_test(model_test SOURCES tests/ball_test.cpp tests/passing_test.cpp tests/field_test.cpp
          tests/sbip_test.cpp LIBS tiki::model TIMEOUT 600)
tiki_test(model_robot_motion_test SOURCES tests/robot_motion_test.cpp LIBS tiki::model)

# The same headers compiled by nvcc: a kernel for the GPU, and nvcc's host build compared with g++'s.
if(TIKI_HAVE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  add_library(tiki_model_cuda_check STATIC tests/device_build.cu)
  target_link_libraries(tiki_model_cuda_check PUBLIC tiki::model CUDA::cudart)
  # model/ is C++17 inside, so nvcc builds it as C++17 (CMake 3.25 has no CUDA20 flag).
  set_target_properties(tiki_model_cuda_check PROPERTIES CUDA_STANDARD 17)
  target_compile_options(tiki_model_cuda_check PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr>)
  tiki_test(model_cuda_test SOURCES tests/device_test.cpp LIBS tiki_model_cuda_check)
endif()

# Speed: a program, not a test (README: benchmarks).
find_package(benchmark REQUIRED)
add_executable(model_bench bench/sbip_bench.cpp bench/robot_motion_bench.cpp)
target_link_libraries(model_bench PRIVATE tiki::model benchmark::benchmark)
tiki_warnings(model_bench)
