# gpu_search/: the paper's DPPS (pass search) with a serial reference and an exact CPU backend;
# a CUDA backend slots in behind the same API (make_backend picks at run time).
add_library(tiki_gpu_search STATIC src/backend.cpp src/scoring.cpp src/reference.cpp src/cpu_backend.cpp
            src/shot_search.cpp src/running_points.cpp)
target_include_directories(tiki_gpu_search PUBLIC include)
target_link_libraries(tiki_gpu_search PUBLIC tiki::model PRIVATE spdlog::spdlog Threads::Threads)
tiki_warnings(tiki_gpu_search)
# The tables' loops vectorise at -O3 (sqrt without errno, selects without traps; AVX2 clones
# chosen at load where the CPU has it).
set_source_files_properties(src/cpu_backend.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
add_library(tiki::gpu_search ALIAS tiki_gpu_search)

tiki_test(gpu_search_test SOURCES tests/pass_search_test.cpp LIBS tiki::gpu_search TIMEOUT 900)
tiki_test(gpu_search_shot_test SOURCES tests/shot_search_test.cpp tests/running_points_test.cpp
          LIBS tiki::gpu_search)

# Speed: a program, not a test.
add_executable(gpu_search_bench bench/pass_search_bench.cpp)
target_link_libraries(gpu_search_bench PRIVATE tiki::gpu_search)
tiki_warnings(gpu_search_bench)
