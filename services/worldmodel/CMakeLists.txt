# tiki-worldmodel: vision/frame, game/referee, radio/feedback -> world/state.
tiki_service(worldmodel SOURCES src/chip.cpp src/tracks.cpp src/world_builder.cpp LIBS tiki::common tiki::model)

# Accuracy against the simulator's truth: a program, not a test (README: benchmarks).
add_executable(worldmodel_bench bench/accuracy_bench.cpp)
target_link_libraries(worldmodel_bench PRIVATE tiki::worldmodel tiki::vision tiki::sim tiki::proto)
tiki_warnings(worldmodel_bench)
