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
  cmake_parse_arguments(T "NETNS" "TIMEOUT" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  # The helpers every test may use (proc.hpp, files.hpp).
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/services/common/tests)
  tiki_warnings(${name})
  if(T_NETNS)
    add_test(NAME ${name} COMMAND ${TIKI_NETNS_RUN} $<TARGET_FILE:${name}> ${T_ARGS})
  else()
    add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()

# A service folder (DESIGN.md §3): the library tiki_<name> (alias tiki::<name>) holding its logic,
# with its public headers under include/, and the thin main.cpp wiring it up as tiki-<name>.
function(tiki_service name)
  cmake_parse_arguments(S "" "" "SOURCES;LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(tiki_${name} STATIC ${S_SOURCES})
  target_include_directories(tiki_${name} PUBLIC include)
  target_link_libraries(tiki_${name} PUBLIC ${S_LIBS} PRIVATE ${S_PRIVATE_LIBS})
  tiki_warnings(tiki_${name})
  add_library(tiki::${name} ALIAS tiki_${name})
  add_executable(tiki-${name} main.cpp)
  target_link_libraries(tiki-${name} PRIVATE tiki_${name} tiki::common ${S_PRIVATE_LIBS})
  tiki_warnings(tiki-${name})
  add_subdirectory(tests)
endfunction()
