# tiki-worldmodel: vision/frame, game/referee, radio/feedback -> world/state.
tiki_service(worldmodel
  SOURCES src/ball_estimator.cpp src/ball_track.cpp src/chip.cpp src/flight_filter.cpp src/latency_estimator.cpp src/robot_track.cpp src/world_builder.cpp
  LIBS tiki::common tiki::model Eigen3::Eigen)

# Accuracy against the simulator's truth: a program, not a test (README: benchmarks).
add_executable(worldmodel_bench bench/accuracy_bench.cpp)
target_link_libraries(worldmodel_bench PRIVATE tiki::worldmodel tiki::vision tiki::sim tiki::proto)
tiki_warnings(worldmodel_bench)
