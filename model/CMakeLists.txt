# model/: the game's physics, header-only, usable on the host and on the GPU.
add_library(tiki_model INTERFACE)
target_include_directories(tiki_model INTERFACE include)
add_library(tiki::model ALIAS tiki_model)

tiki_test(model_test SOURCES tests/ball_test.cpp tests/passing_test.cpp tests/field_test.cpp
          LIBS tiki::model)
