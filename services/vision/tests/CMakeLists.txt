tiki_test(vision_test SOURCES decoder_test.cpp LIBS tiki::vision tiki::proto)
target_compile_definitions(vision_test PRIVATE TIKI_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures")
