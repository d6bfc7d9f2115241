# tiki-sim: the field simulator (SSL simulation protocol in, SSL-Vision packets out).
tiki_service(sim SOURCES src/world.cpp src/vision.cpp src/protocol.cpp src/truth.cpp src/simulation.cpp
             LIBS tiki::model tiki::proto tiki::common PRIVATE_LIBS tiki::protobuf_log)
