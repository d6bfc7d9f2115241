# tiki-gc: the test rig's game controller (sim/truth in, Referee packets and teleports out).
tiki_service(gc SOURCES src/match.cpp src/fouls.cpp src/match_stats.cpp src/truth.cpp
                     src/game_controller.cpp
             LIBS tiki::common tiki::model tiki::proto nlohmann_json::nlohmann_json
             PRIVATE_LIBS tiki::protobuf_log)
