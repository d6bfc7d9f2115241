# tiki-sim: the field simulator (SSL simulation protocol in, SSL-Vision packets out).
add_library(tiki_sim STATIC src/world.cpp src/vision.cpp src/protocol.cpp)
target_include_directories(tiki_sim PUBLIC include)
target_link_libraries(tiki_sim PUBLIC tiki::model tiki::proto tiki::common)
tiki_warnings(tiki_sim)
add_library(tiki::sim ALIAS tiki_sim)

add_executable(tiki-sim main.cpp)
target_link_libraries(tiki-sim PRIVATE tiki::sim tiki::common)
tiki_warnings(tiki-sim)

add_subdirectory(tests)
