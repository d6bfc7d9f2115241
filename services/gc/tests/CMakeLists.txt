tiki_test(gc_match_test SOURCES match_test.cpp match_flow_test.cpp LIBS tiki::gc)
tiki_test(gc_fouls_test SOURCES fouls_test.cpp LIBS tiki::gc)
# The referee's view through the cameras, on tiki-sim's world and Realistic cameras.
tiki_test(gc_vision_truth_test SOURCES vision_truth_test.cpp LIBS tiki::gc tiki::sim)
# The loop around the match (packets, teleports and answers, health, summary) with the test's clock.
tiki_test(gc_game_controller_test SOURCES game_controller_test.cpp LIBS tiki::gc)

# End to end: the real binary as a child; DDS and UDP inside the test's private network namespace.
tiki_test(gc_e2e_test NETNS TIMEOUT 120 SOURCES gc_e2e_test.cpp LIBS tiki::gc tiki::common)
target_compile_definitions(gc_e2e_test PRIVATE TIKI_GC_BINARY="$<TARGET_FILE:tiki-gc>")
add_dependencies(gc_e2e_test tiki-gc)
# The same binary refereeing from the cameras: tiki-sim's world and Realistic cameras in the test.
tiki_test(gc_vision_e2e_test NETNS TIMEOUT 120 SOURCES gc_vision_e2e_test.cpp LIBS tiki::gc tiki::sim tiki::common)
target_compile_definitions(gc_vision_e2e_test PRIVATE TIKI_GC_BINARY="$<TARGET_FILE:tiki-gc>")
add_dependencies(gc_vision_e2e_test tiki-gc)
