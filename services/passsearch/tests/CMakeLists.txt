tiki_test(passsearch_test SOURCES search_io_test.cpp LIBS tiki::passsearch)
