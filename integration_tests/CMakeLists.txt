# Tests that start many processes: the whole stack walking end to end.
tiki_test(skeleton_test NETNS TIMEOUT 240 SOURCES skeleton_test.cpp LIBS tiki::common tiki::proto)
target_compile_definitions(skeleton_test PRIVATE
  TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  TIKI_MATCH_STACK="${TIKI_DEPLOY_DIR}/stacks/match.yaml")
add_dependencies(skeleton_test tiki-launch tiki-sim tiki-gc tiki-record tiki-viewer tiki-vision tiki-referee tiki-worldmodel
                 tiki-passsearch tiki-decision tiki-skills tiki-radio)

# A whole match to its end (two one-minute halves): POST_GAME, a table that adds up, and the same
# table from the match's log.
tiki_test(match_rig_test NETNS TIMEOUT 900 SOURCES match_rig_test.cpp LIBS tiki::common
          ARGS --gtest_filter=MatchRig.TwoOneMinute*)
target_compile_definitions(match_rig_test PRIVATE
  TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  TIKI_MATCH_STACK="${TIKI_DEPLOY_DIR}/stacks/match.yaml")
add_dependencies(match_rig_test tiki-launch tiki-sim tiki-gc tiki-record tiki-stats tiki-viewer tiki-vision tiki-referee tiki-worldmodel
                 tiki-passsearch tiki-decision tiki-decision-baseline tiki-skills tiki-radio)
# Eighteen processes with 22 robots fill both cores: alone, so that it neither slows the timed tests
# nor is slowed by them.
set_tests_properties(match_rig_test PROPERTIES RUN_SERIAL TRUE)
# Two halves of 5 minutes (about half an hour): goals, and tiki scores more. Long, so not part of the
# default run (deploy/test.sh leaves out the label "long"; `deploy/test.sh -L long` runs it).
add_test(NAME whole_match_test COMMAND ${TIKI_NETNS_RUN} $<TARGET_FILE:match_rig_test>
         --gtest_filter=MatchRig.AWholeMatch*)
set_tests_properties(whole_match_test PROPERTIES RUN_SERIAL TRUE TIMEOUT 4800 LABELS long)

# A stronger decider takes the robots over and gives them back (exclusive ownership); a standby
# takes over from a killed primary within 100 ms, twenty times: alone, as the timing is the test.
tiki_test(decider_takeover_test NETNS TIMEOUT 240 SOURCES decider_takeover_test.cpp LIBS tiki::common)
target_compile_definitions(decider_takeover_test PRIVATE TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(decider_takeover_test tiki-decision tiki-decision-baseline)
set_tests_properties(decider_takeover_test PROPERTIES RUN_SERIAL TRUE)

# Garbage at 10,000 a second on the vision and referee groups and the simulator's ports, and a second
# sender: one source, one field, a robot still driven, quiet logs.
tiki_test(vision_flood_test NETNS TIMEOUT 60 SOURCES vision_flood_test.cpp LIBS tiki::common tiki::proto)
target_compile_definitions(vision_flood_test PRIVATE TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           TIKI_PEERS_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures/peers")
add_dependencies(vision_flood_test tiki-sim tiki-vision tiki-referee tiki-topic)

# Every service's configuration file loads and names only parameters the service knows.
foreach(svc sim gc vision referee worldmodel passsearch decision skills radio topic record replay viewer)
  add_test(NAME config_file_${svc} COMMAND tiki-${svc} --print_config)
endforeach()
add_test(NAME config_file_launch COMMAND tiki-launch ${TIKI_DEPLOY_DIR}/stacks/match.yaml --print_config)
# tiki-sim's realism profiles load and name only its parameters.
foreach(profile None Realistic)
  add_test(NAME realism_profile_${profile} COMMAND tiki-sim --realism=${profile} --print_config)
endforeach()
# ... and is exactly what the parameters' declarations make (defaults, units, meanings).
add_test(NAME config_files_match_declarations
         COMMAND ${TIKI_DEPLOY_DIR}/config-files.sh --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})

# The plain CMake way (the default generator, Make) configures and builds the protocol library.
add_test(NAME plain_cmake_build COMMAND ${TIKI_DEPLOY_DIR}/plain-build-check.sh)
set_tests_properties(plain_cmake_build PROPERTIES TIMEOUT 900)

# From camera to radio packet through the whole stack: a program, not a test (README: benchmarks).
add_executable(pipeline_bench bench/pipeline_bench.cpp)
target_link_libraries(pipeline_bench PRIVATE tiki::common tiki::proto)
target_include_directories(pipeline_bench PRIVATE ${CMAKE_SOURCE_DIR}/services/common/tests)
target_compile_definitions(pipeline_bench PRIVATE TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           TIKI_NETNS_RUN="${TIKI_NETNS_RUN}")
tiki_warnings(pipeline_bench)
add_dependencies(pipeline_bench tiki-vision tiki-worldmodel tiki-passsearch tiki-decision tiki-skills
                 tiki-radio)

# A stack on a recorded game: the simulator's vision recorded, then played back to vision and the
# world model.
tiki_test(replay_stack_test NETNS TIMEOUT 120 SOURCES replay_stack_test.cpp LIBS tiki::common tiki::proto tiki::record)
target_compile_definitions(replay_stack_test PRIVATE TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(replay_stack_test tiki-sim tiki-record tiki-replay tiki-vision tiki-worldmodel)

# The paper's Table 1 over whole matches against the baseline: a program, not a test (README).
add_executable(match_bench bench/match_bench.cpp)
target_link_libraries(match_bench PRIVATE tiki::gc tiki::stats)
target_include_directories(match_bench PRIVATE ${CMAKE_SOURCE_DIR}/services/common/tests)
target_compile_definitions(match_bench PRIVATE TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           TIKI_NETNS_RUN="${TIKI_NETNS_RUN}" TIKI_MATCH_STACK="${TIKI_DEPLOY_DIR}/stacks/match.yaml")
tiki_warnings(match_bench)
add_dependencies(match_bench tiki-launch tiki-sim tiki-gc tiki-record tiki-viewer tiki-vision tiki-referee
                 tiki-worldmodel tiki-passsearch tiki-decision tiki-decision-baseline tiki-skills tiki-radio)

# Each of a team's processes killed (-9) in turn during a match: the robots stop within 100 ms, the
# launcher restarts the process, play resumes within 2 s. Eighteen processes fill both cores: alone.
tiki_test(crash_restart_test NETNS TIMEOUT 300 SOURCES crash_restart_test.cpp LIBS tiki::common)
target_compile_definitions(crash_restart_test PRIVATE
  TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  TIKI_MATCH_STACK="${TIKI_DEPLOY_DIR}/stacks/match.yaml")
add_dependencies(crash_restart_test tiki-launch tiki-sim tiki-gc tiki-record tiki-viewer tiki-vision tiki-referee
                 tiki-worldmodel tiki-passsearch tiki-decision tiki-decision-baseline tiki-skills tiki-radio)
set_tests_properties(crash_restart_test PROPERTIES RUN_SERIAL TRUE)

# The venue layout (deploy/stacks/venue-*.yaml) on three hosts in their own namespaces on a bridge,
# a fourth for the simulated field: it plays, a shard dies and rejoins, the GPU host's link is cut
# and comes back. As many processes as a match: alone.
tiki_test(venue_test NETNS TIMEOUT 300 SOURCES venue_test.cpp LIBS tiki::common)
target_compile_definitions(venue_test PRIVATE TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(venue_test tiki-launch tiki-sim tiki-gc tiki-viewer tiki-vision tiki-referee tiki-worldmodel
                 tiki-passsearch tiki-decision tiki-decision-baseline tiki-skills tiki-radio tiki-topic)
set_tests_properties(venue_test PROPERTIES RUN_SERIAL TRUE)

# DDS Security (deploy/security/make-certs.sh): without our certificates nothing reaches the radio
# nor is read; a host whose permissions lack a topic cannot write it.
tiki_test(dds_security_test NETNS TIMEOUT 120 SOURCES dds_security_test.cpp LIBS tiki::common tiki::proto)
target_compile_definitions(dds_security_test PRIVATE TIKI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(dds_security_test tiki-radio)
# tiki-radio's robot specs taken by tiki-sim's protocol (no sockets).
tiki_test(robot_specs_test SOURCES robot_specs_test.cpp LIBS tiki::radio tiki::sim)
