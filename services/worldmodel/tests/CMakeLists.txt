tiki_test(worldmodel_test SOURCES world_builder_test.cpp filter_test.cpp tracking_test.cpp ball_estimator_test.cpp
          LIBS tiki::worldmodel)
# The horizon on grSim's real clock capture, mapped by the vision's clock model.
tiki_test(worldmodel_horizon_test SOURCES horizon_test.cpp LIBS tiki::worldmodel tiki::vision)
target_compile_definitions(worldmodel_horizon_test PRIVATE
                           TIKI_PEERS_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures/peers")
# The stamps' error measured from our robots' starts, on tiki-sim's world and cameras.
tiki_test(worldmodel_latency_test SOURCES latency_test.cpp LIBS tiki::worldmodel tiki::vision tiki::sim tiki::proto)
