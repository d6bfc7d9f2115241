tiki_test(stats_test SOURCES log_table_test.cpp LIBS tiki::stats tiki::proto)
