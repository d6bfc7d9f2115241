tiki_test(referee_test SOURCES decoder_test.cpp LIBS tiki::referee tiki::proto)
