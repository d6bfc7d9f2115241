# Robot motion tests (included from model/'s CMakeLists).
tiki_test(model_robot_motion_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/robot_motion_test.cpp
          LIBS tiki::model)
