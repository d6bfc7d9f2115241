add_library(tiki_worldmodel STATIC src/world_builder.cpp)
target_include_directories(tiki_worldmodel PUBLIC include)
target_link_libraries(tiki_worldmodel PUBLIC tiki::common)
tiki_warnings(tiki_worldmodel)
add_library(tiki::worldmodel ALIAS tiki_worldmodel)

add_executable(tiki-worldmodel main.cpp)
target_link_libraries(tiki-worldmodel PRIVATE tiki::worldmodel)
tiki_warnings(tiki-worldmodel)

add_subdirectory(tests)
