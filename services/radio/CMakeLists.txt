# services/radio: control/command to the robots (here: a simulator over the SSL simulation
# protocol), radio/feedback back. The logic (command table, checks, packet encoding) is tiki::radio;
# main.cpp wires it to DDS, the UDP socket and the send timer.
add_library(tiki_radio STATIC src/backend.cpp src/command_table.cpp src/sim_backend.cpp)
target_include_directories(tiki_radio PUBLIC include)
target_link_libraries(tiki_radio PUBLIC tiki::common tiki::proto)
tiki_warnings(tiki_radio)
add_library(tiki::radio ALIAS tiki_radio)

add_executable(tiki-radio main.cpp)
target_link_libraries(tiki-radio PRIVATE tiki::radio tiki::common)
tiki_warnings(tiki-radio)

add_subdirectory(tests)
