# tiki-skills: decision/intent, world/state -> control/command.
tiki_service(skills SOURCES src/frame_commands.cpp src/motion.cpp LIBS tiki::common tiki::model)
