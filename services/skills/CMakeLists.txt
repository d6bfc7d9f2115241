add_library(tiki_skills STATIC src/motion.cpp)
target_include_directories(tiki_skills PUBLIC include)
target_link_libraries(tiki_skills PUBLIC tiki::common tiki::model)
tiki_warnings(tiki_skills)
add_library(tiki::skills ALIAS tiki_skills)

add_executable(tiki-skills main.cpp)
target_link_libraries(tiki-skills PRIVATE tiki::skills)
tiki_warnings(tiki-skills)

add_subdirectory(tests)
