# tiki-worldmodel: vision/frame, game/referee, radio/feedback -> world/state.
tiki_service(worldmodel SOURCES src/tracks.cpp src/world_builder.cpp LIBS tiki::common tiki::model)
