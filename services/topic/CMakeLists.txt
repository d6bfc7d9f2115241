# services/topic: tiki-topic, a command-line tool to list, echo and time the topics of the table.
add_library(tiki_topic STATIC src/topic.cpp)
target_include_directories(tiki_topic PUBLIC include)
target_link_libraries(tiki_topic PUBLIC tiki::idl fmt::fmt)
tiki_warnings(tiki_topic)
add_library(tiki::topic ALIAS tiki_topic)

add_executable(tiki-topic main.cpp)
target_link_libraries(tiki-topic PRIVATE tiki::topic tiki::common)
tiki_warnings(tiki-topic)

add_subdirectory(tests)
