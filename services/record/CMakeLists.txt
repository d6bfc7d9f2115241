# tiki-record (the league's multicast -> a league log file) and tiki-replay (a log -> the multicast).
tiki_service(record SOURCES src/log_file.cpp src/check.cpp src/replay.cpp src/topic_recorder.cpp src/groups.cpp
             LIBS tiki::common PRIVATE_LIBS tiki::proto tiki::protobuf_log)
add_executable(tiki-replay replay_main.cpp)
target_link_libraries(tiki-replay PRIVATE tiki_record tiki::common)
tiki_warnings(tiki-replay)
