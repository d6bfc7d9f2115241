# Helpers shared by every folder of the build.

# Warnings for the project's own code (generated code is built without them).
function(tiki_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                              -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra>)
endfunction()

# A GoogleTest binary; runs inside a private network namespace when NETNS is given, because it opens
# sockets or DDS participants (DESIGN.md §5).
set(TIKI_NETNS_RUN ${CMAKE_SOURCE_DIR}/deploy/netns-run.sh)
function(tiki_test name)
  cmake_parse_arguments(T "NETNS" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  tiki_warnings(${name})
  if(T_NETNS)
    add_test(NAME ${name} COMMAND ${TIKI_NETNS_RUN} $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()
