# tiki-launch: the stack launcher and supervisor (reads system/status).
tiki_service(launch SOURCES src/stack.cpp src/supervisor.cpp LIBS tiki::common yaml-cpp spdlog::spdlog)
