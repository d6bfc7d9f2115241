# tiki-stats: the paper's Table 1 from league logs, with the game controller's counting.
tiki_service(stats SOURCES src/log_table.cpp
             LIBS tiki::gc tiki::record tiki::common nlohmann_json::nlohmann_json
             PRIVATE_LIBS tiki::proto)
