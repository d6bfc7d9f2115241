# The core's sources, compiled for the host and for the Cortex-M7 alike.
set(TIKI_FW_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/../core/src/kicker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../core/src/kinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../core/src/robot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../core/src/watchdog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../core/src/wheel_control.cpp)
