# tiki-decision: world/state, game/referee, pass/map -> decision/intent.
tiki_service(decision SOURCES src/simple_play.cpp LIBS tiki::common tiki::model)
