# tiki-decision and tiki-decision-baseline: world/state, game/referee, pass/map -> decision/intent.
tiki_service(decision SOURCES src/game_state.cpp src/decider.cpp src/set_plays.cpp src/guard.cpp
             src/simple_play.cpp src/baseline.cpp src/service.cpp
             LIBS tiki::common tiki::model)
add_executable(tiki-decision-baseline baseline_main.cpp)
target_link_libraries(tiki-decision-baseline PRIVATE tiki_decision tiki::common)
tiki_warnings(tiki-decision-baseline)
