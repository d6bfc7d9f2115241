tiki_test(decision_test SOURCES simple_play_test.cpp LIBS tiki::decision)
