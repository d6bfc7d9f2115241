tiki_test(vision_test SOURCES decoder_test.cpp source_test.cpp LIBS tiki::vision tiki::proto)
target_compile_definitions(vision_test PRIVATE TIKI_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures")
# The clock model on the peers' clock captures.
tiki_test(vision_clock_test SOURCES clock_sync_test.cpp LIBS tiki::vision)
target_compile_definitions(vision_clock_test PRIVATE
                           TIKI_PEERS_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures/peers")

# The decoder under AddressSanitizer and UndefinedBehaviorSanitizer, fed a million mutants.
add_executable(vision_fuzz_test fuzz_test.cpp ../src/decoder.cpp ../src/clock_sync.cpp)
target_include_directories(vision_fuzz_test PRIVATE ../include)
target_link_libraries(vision_fuzz_test PRIVATE tiki::common tiki::proto GTest::gtest_main)
target_compile_definitions(vision_fuzz_test PRIVATE TIKI_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures")
target_compile_options(vision_fuzz_test PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
                       -fno-omit-frame-pointer)
target_link_options(vision_fuzz_test PRIVATE -fsanitize=address,undefined)
tiki_warnings(vision_fuzz_test)
add_test(NAME vision_fuzz_test COMMAND vision_fuzz_test)
set_tests_properties(vision_fuzz_test PROPERTIES TIMEOUT 600)
