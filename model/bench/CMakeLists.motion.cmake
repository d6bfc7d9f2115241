# Robot motion benchmark (included from model/'s CMakeLists): prints ns per call.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(model_robot_motion_bench ${CMAKE_CURRENT_LIST_DIR}/robot_motion_bench.cpp)
  target_link_libraries(model_robot_motion_bench PRIVATE tiki::model benchmark::benchmark)
  tiki_warnings(model_robot_motion_bench)
else()
  message(STATUS "tiki: Google Benchmark not found, no model_robot_motion_bench")
endif()
