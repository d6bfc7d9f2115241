# tiki-sim: the field simulator (SSL simulation protocol in, SSL-Vision packets out).
tiki_service(sim SOURCES src/world.cpp src/ball_physics.cpp src/robot_physics.cpp src/collisions.cpp src/body.cpp src/vision.cpp src/protocol.cpp src/truth.cpp src/simulation.cpp
             LIBS tiki::model tiki::proto tiki::common PRIVATE_LIBS tiki::protobuf_log)

# The step cost with 22 robots against the step period: a program, not a test (README: benchmarks).
add_executable(sim_step_bench bench/sim_step_bench.cpp)
target_link_libraries(sim_step_bench PRIVATE tiki::sim)
tiki_warnings(sim_step_bench)

# SBIP's interception time against when a robot in the sim reaches the ball (README: benchmarks).
add_executable(sbip_bench bench/sbip_bench.cpp)
target_link_libraries(sbip_bench PRIVATE tiki::sim)
tiki_warnings(sbip_bench)
