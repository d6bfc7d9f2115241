add_library(tiki_vision STATIC src/clock_sync.cpp src/decoder.cpp)
target_include_directories(tiki_vision PUBLIC include)
target_link_libraries(tiki_vision PUBLIC tiki::common PRIVATE tiki::proto)
tiki_warnings(tiki_vision)
add_library(tiki::vision ALIAS tiki_vision)

add_executable(tiki-vision main.cpp)
target_link_libraries(tiki-vision PRIVATE tiki::vision)
tiki_warnings(tiki-vision)

add_subdirectory(tests)
