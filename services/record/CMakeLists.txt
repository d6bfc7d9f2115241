# tiki-record (the league's multicast -> a league log file) and tiki-replay (a log -> the multicast).
tiki_service(record SOURCES src/log_file.cpp src/check.cpp src/replay.cpp src/topic_recorder.cpp src/groups.cpp
             LIBS tiki::common PRIVATE_LIBS tiki::proto tiki::protobuf_log)
add_executable(tiki-replay replay_main.cpp)
target_link_libraries(tiki-replay PRIVATE tiki_record tiki::common)
tiki_warnings(tiki-replay)

# A whole match's multicast recorded without loss (README: benchmarks): a program, not a test.
add_executable(record_soak bench/record_soak.cpp)
target_link_libraries(record_soak PRIVATE tiki_record tiki::common tiki::proto)
target_include_directories(record_soak PRIVATE tests ${CMAKE_SOURCE_DIR}/services/common/tests)
target_compile_definitions(record_soak PRIVATE TIKI_NETNS_RUN="${TIKI_NETNS_RUN}"
                           TIKI_RECORD_BINARY="$<TARGET_FILE:tiki-record>" TIKI_REPLAY_BINARY="$<TARGET_FILE:tiki-replay>"
                           TIKI_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures")
tiki_warnings(record_soak)
add_dependencies(record_soak tiki-record tiki-replay)
