# tiki-gc: the test rig's game controller (sim/truth or the cameras in, Referee packets and teleports out).
tiki_service(gc SOURCES src/match.cpp src/fouls.cpp src/match_stats.cpp src/truth.cpp
                     src/game_controller.cpp src/vision_truth.cpp
             LIBS tiki::common tiki::model tiki::proto tiki::vision tiki::worldmodel nlohmann_json::nlohmann_json
             PRIVATE_LIBS tiki::protobuf_log)
