tiki_test(skills_test SOURCES motion_test.cpp LIBS tiki::skills)
