tiki_test(worldmodel_test SOURCES world_builder_test.cpp filter_test.cpp LIBS tiki::worldmodel)
