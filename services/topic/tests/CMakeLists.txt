# The dispatch table, QoS text, rate window and command line: no DDS.
tiki_test(topic_logic_test SOURCES topic_logic_test.cpp LIBS tiki::topic)

# tiki-topic as a child process against writers and readers of the test.
tiki_test(topic_test NETNS SOURCES topic_test.cpp LIBS tiki::topic tiki::common)
target_compile_definitions(topic_test PRIVATE TIKI_TOPIC_BIN="$<TARGET_FILE:tiki-topic>")
add_dependencies(topic_test tiki-topic)
