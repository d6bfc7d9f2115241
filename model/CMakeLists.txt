# model/: the game's physics, header-only, usable on the host and on the GPU.
add_library(tiki_model INTERFACE)
target_include_directories(tiki_model INTERFACE include)
add_library(tiki::model ALIAS tiki_model)
