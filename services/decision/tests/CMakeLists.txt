tiki_test(decision_test SOURCES simple_play_test.cpp game_state_test.cpp set_plays_test.cpp
          baseline_test.cpp maps_test.cpp paper_play_test.cpp LIBS tiki::decision)
