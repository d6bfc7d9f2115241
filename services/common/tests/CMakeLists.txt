add_executable(dds_peer dds_peer.cpp)
target_link_libraries(dds_peer PRIVATE tiki::common)
tiki_warnings(dds_peer)

tiki_test(dds_test NETNS SOURCES dds_test.cpp LIBS tiki::common)
target_compile_definitions(dds_test PRIVATE TIKI_DDS_PEER="$<TARGET_FILE:dds_peer>")
add_dependencies(dds_test dds_peer)

tiki_test(config_test SOURCES config_test.cpp LIBS tiki::common)
tiki_test(physics_test SOURCES physics_test.cpp LIBS tiki::common)
tiki_test(pass_merge_test SOURCES pass_merge_test.cpp LIBS tiki::common)

# The loop's checks of what it is handed (readers, sockets): DDS and UDP, so in a namespace.
tiki_test(loop_test NETNS SOURCES loop_test.cpp LIBS tiki::common TIMEOUT 60)
tiki_test(utf8_test SOURCES utf8_test.cpp LIBS tiki::common tiki::protobuf_log tiki::proto)
