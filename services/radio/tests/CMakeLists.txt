tiki_test(radio_logic_test SOURCES radio_logic_test.cpp LIBS tiki::radio)

# The real tiki-radio as a child process, with the test as the simulator (sockets and DDS: netns).
tiki_test(radio_e2e_test NETNS SOURCES radio_e2e_test.cpp LIBS tiki::radio tiki::common)
target_include_directories(radio_e2e_test PRIVATE ${CMAKE_SOURCE_DIR}/services/common/tests)
target_compile_definitions(radio_e2e_test PRIVATE TIKI_RADIO_BIN="$<TARGET_FILE:tiki-radio>")
add_dependencies(radio_e2e_test tiki-radio)
