add_library(tiki_passsearch STATIC src/direct_pass.cpp)
target_include_directories(tiki_passsearch PUBLIC include)
target_link_libraries(tiki_passsearch PUBLIC tiki::common tiki::model)
tiki_warnings(tiki_passsearch)
add_library(tiki::passsearch ALIAS tiki_passsearch)

add_executable(tiki-passsearch main.cpp)
target_link_libraries(tiki-passsearch PRIVATE tiki::passsearch)
tiki_warnings(tiki-passsearch)

add_subdirectory(tests)
