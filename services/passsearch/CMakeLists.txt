# tiki-passsearch: world/state -> pass/map.
tiki_service(passsearch SOURCES src/direct_pass.cpp LIBS tiki::common tiki::model)
