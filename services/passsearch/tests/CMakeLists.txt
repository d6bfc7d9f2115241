tiki_test(passsearch_test SOURCES search_io_test.cpp shot_run_io_test.cpp LIBS tiki::passsearch)

# The real tiki-passsearch, two shards, with the test as the world model (DDS: netns).
tiki_test(passsearch_e2e_test NETNS SOURCES passsearch_e2e_test.cpp LIBS tiki::passsearch tiki::common TIMEOUT 120)
target_compile_definitions(passsearch_e2e_test PRIVATE TIKI_PASSSEARCH_BIN="$<TARGET_FILE:tiki-passsearch>")
add_dependencies(passsearch_e2e_test tiki-passsearch)

# The same two shards answering shot/map and run/map beside pass/map (DDS: netns).
tiki_test(passsearch_shot_run_e2e_test NETNS SOURCES shot_run_e2e_test.cpp LIBS tiki::passsearch tiki::common TIMEOUT 120)
target_compile_definitions(passsearch_shot_run_e2e_test PRIVATE TIKI_PASSSEARCH_BIN="$<TARGET_FILE:tiki-passsearch>")
add_dependencies(passsearch_shot_run_e2e_test tiki-passsearch)
