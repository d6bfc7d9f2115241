tiki_test(proto_test SOURCES proto_test.cpp LIBS tiki::proto)
target_compile_definitions(proto_test PRIVATE TIKI_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures")
