# tiki-skills: decision/intent, world/state -> control/command.
tiki_service(skills SOURCES src/motion.cpp LIBS tiki::common tiki::model)
