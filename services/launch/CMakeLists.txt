# services/launch: tiki-launch, the stack launcher and supervisor (DESIGN.md §2: reads system/status).
add_library(tiki_launch STATIC src/stack.cpp src/supervisor.cpp)
target_include_directories(tiki_launch PUBLIC include)
target_link_libraries(tiki_launch PUBLIC tiki::common yaml-cpp spdlog::spdlog)
tiki_warnings(tiki_launch)
add_library(tiki::launch ALIAS tiki_launch)

add_executable(tiki-launch main.cpp)
target_link_libraries(tiki-launch PRIVATE tiki::launch tiki::common)
tiki_warnings(tiki-launch)

add_subdirectory(tests)
