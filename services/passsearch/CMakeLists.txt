# tiki-passsearch: world/state -> pass/map, with gpu_search's DPPS.
tiki_service(passsearch SOURCES src/search_io.cpp src/shot_run_io.cpp LIBS tiki::common tiki::gpu_search)
