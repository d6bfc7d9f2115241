# tiki-skills: decision/intent, world/state, vision/geometry -> control/command, skills/state.
tiki_service(skills SOURCES src/frame_commands.cpp src/motion.cpp src/path.cpp src/check.cpp
             src/skill.cpp src/go_to.cpp src/kick.cpp src/receive.cpp src/keep_goal.cpp
             src/stand_ins.cpp
             LIBS tiki::common tiki::model)
