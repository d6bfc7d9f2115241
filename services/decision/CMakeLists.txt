add_library(tiki_decision STATIC src/simple_play.cpp)
target_include_directories(tiki_decision PUBLIC include)
target_link_libraries(tiki_decision PUBLIC tiki::common tiki::model)
tiki_warnings(tiki_decision)
add_library(tiki::decision ALIAS tiki_decision)

add_executable(tiki-decision main.cpp)
target_link_libraries(tiki-decision PRIVATE tiki::decision)
tiki_warnings(tiki-decision)

add_subdirectory(tests)
