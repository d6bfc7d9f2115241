tiki_test(skills_test SOURCES motion_test.cpp frame_commands_test.cpp check_test.cpp skills_sim_test.cpp
          ball_skills_sim_test.cpp defence_sim_test.cpp
          planner_sim_test.cpp
          LIBS tiki::skills tiki::sim)
# 1,000 closed-loop scenes of 22 robots: its own entry, it takes longer than the rest.
tiki_test(skills_scenes_test SOURCES scenes_sim_test.cpp LIBS tiki::skills tiki::sim)
