# tiki-skills: decision/intent, world/state, vision/geometry -> control/command, skills/state.
tiki_service(skills SOURCES src/frame_commands.cpp src/motion.cpp src/path.cpp src/obstacles.cpp
             src/planner.cpp src/crash.cpp src/check.cpp
             src/skill.cpp src/go_to.cpp src/kick.cpp src/receive.cpp src/catch.cpp src/intercept.cpp
             src/carry.cpp src/keep_goal.cpp src/mark.cpp src/drag.cpp
             LIBS tiki::common tiki::model)

# The planner's time per robot and per frame against the 1 ms budget: a program, not a test
# (README: benchmarks).
add_executable(skills_bench bench/skills_bench.cpp)
target_link_libraries(skills_bench PRIVATE tiki::skills)
tiki_warnings(skills_bench)

# The motion against model/'s time_to_stop_at and time_to_reach, closed loop on the simulator in
# process (the tests' loop): a program, not a test (README: benchmarks).
add_executable(skills_motion_bench bench/motion_bench.cpp)
target_include_directories(skills_motion_bench PRIVATE tests)
target_link_libraries(skills_motion_bench PRIVATE tiki::skills tiki::sim)
tiki_warnings(skills_motion_bench)
