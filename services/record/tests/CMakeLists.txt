tiki_test(record_test SOURCES log_file_test.cpp replay_test.cpp LIBS tiki::record)

# End to end: tiki-replay plays a log onto multicast, tiki-record writes what it hears, inside the
# test's private network namespace; the log is made from a real grSim capture.
tiki_test(record_e2e_test NETNS TIMEOUT 120 SOURCES record_e2e_test.cpp LIBS tiki::record tiki::common tiki::proto)
target_compile_definitions(record_e2e_test PRIVATE TIKI_RECORD_BINARY="$<TARGET_FILE:tiki-record>"
                           TIKI_REPLAY_BINARY="$<TARGET_FILE:tiki-replay>"
                           TIKI_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures")
add_dependencies(record_e2e_test tiki-record tiki-replay)
