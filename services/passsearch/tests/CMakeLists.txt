tiki_test(passsearch_test SOURCES direct_pass_test.cpp LIBS tiki::passsearch)
