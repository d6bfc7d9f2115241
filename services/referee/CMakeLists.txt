add_library(tiki_referee STATIC src/decoder.cpp)
target_include_directories(tiki_referee PUBLIC include)
target_link_libraries(tiki_referee PUBLIC tiki::common PRIVATE tiki::proto)
tiki_warnings(tiki_referee)
add_library(tiki::referee ALIAS tiki_referee)

add_executable(tiki-referee main.cpp)
target_link_libraries(tiki-referee PRIVATE tiki::referee)
tiki_warnings(tiki-referee)

add_subdirectory(tests)
