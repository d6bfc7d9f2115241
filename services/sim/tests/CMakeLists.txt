tiki_test(sim_world_test SOURCES world_test.cpp LIBS tiki::sim)
tiki_test(sim_vision_test SOURCES vision_test.cpp LIBS tiki::sim)
tiki_test(sim_protocol_test SOURCES protocol_test.cpp LIBS tiki::sim)
# The replies decoded by protoc with the peers' own message layouts, as grSim's and ER-Force's
# clients read them.
target_compile_definitions(sim_protocol_test PRIVATE
                           TIKI_PEERS_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures/peers"
                           TIKI_PROTOC="$<TARGET_FILE:protobuf::protoc>")

# End to end: the real binary as a child, UDP and DDS inside the test's private network namespace.
tiki_test(sim_e2e_test NETNS TIMEOUT 120 SOURCES sim_e2e_test.cpp LIBS tiki::sim tiki::common)
target_compile_definitions(sim_e2e_test PRIVATE TIKI_SIM_BINARY="$<TARGET_FILE:tiki-sim>")
add_dependencies(sim_e2e_test tiki-sim)

# The sim's own physics: the ball (slide, roll, chip, bounces) and the robots (motors, collisions).
tiki_test(sim_ball_physics_test SOURCES ball_physics_test.cpp LIBS tiki::sim)
tiki_test(sim_robot_physics_test SOURCES robot_physics_test.cpp LIBS tiki::sim)

# The running simulation (steps owed, frame and truth rates, latency, datagrams) with the test's clock.
tiki_test(sim_simulation_test SOURCES simulation_test.cpp LIBS tiki::sim)
