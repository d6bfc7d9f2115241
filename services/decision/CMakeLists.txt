# tiki-decision and tiki-decision-baseline: world/state, game/referee, pass/map, shot/map, run/map
# -> decision/intent, decision/debug.
tiki_service(decision SOURCES src/game_state.cpp src/decider.cpp src/set_plays.cpp src/guard.cpp
             src/simple_play.cpp src/baseline.cpp src/service.cpp src/maps.cpp src/debug.cpp
             src/roles.cpp src/attack.cpp src/free_kick.cpp src/running.cpp src/defense.cpp
             src/paper_play.cpp
             LIBS tiki::common tiki::model tiki::gpu_search)
add_executable(tiki-decision-baseline baseline_main.cpp)
target_link_libraries(tiki-decision-baseline PRIVATE tiki_decision tiki::common)
tiki_warnings(tiki-decision-baseline)
add_executable(decision_bench bench/decision_bench.cpp)
target_link_libraries(decision_bench PRIVATE tiki_decision tiki::common)
target_include_directories(decision_bench PRIVATE tests)
tiki_warnings(decision_bench)
