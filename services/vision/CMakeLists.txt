# tiki-vision: SSL-Vision packets -> vision/frame, vision/geometry.
tiki_service(vision SOURCES src/clock_sync.cpp src/decoder.cpp LIBS tiki::common
             PRIVATE_LIBS tiki::proto tiki::protobuf_log)
