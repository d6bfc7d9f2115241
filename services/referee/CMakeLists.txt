# tiki-referee: game controller packets -> game/referee.
tiki_service(referee SOURCES src/decoder.cpp LIBS tiki::common PRIVATE_LIBS tiki::proto tiki::protobuf_log)
