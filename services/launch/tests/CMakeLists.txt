# The test peer: a minimal tiki process (run_service) that the stacks of launch_test supervise.
add_executable(launch_peer launch_peer.cpp)
target_link_libraries(launch_peer PRIVATE tiki::common)
tiki_warnings(launch_peer)

# Stack files and supervision with plain programs (sh, sleep): no sockets.
tiki_test(launch_stack_test SOURCES stack_test.cpp LIBS tiki::launch)

# tiki-launch end to end with DDS: real processes on two domains.
tiki_test(launch_test NETNS SOURCES launch_test.cpp LIBS tiki::launch tiki::common)
target_compile_definitions(launch_test PRIVATE TIKI_LAUNCH_BIN="$<TARGET_FILE:tiki-launch>")
add_dependencies(launch_test tiki-launch launch_peer)
