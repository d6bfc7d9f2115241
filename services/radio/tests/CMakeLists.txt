tiki_test(radio_logic_test SOURCES radio_logic_test.cpp LIBS tiki::radio)
target_compile_definitions(radio_logic_test PRIVATE
                           TIKI_PEERS_DIR="${CMAKE_SOURCE_DIR}/idl/tests/fixtures/peers")

# The real tiki-radio as a child process, with the test as the simulator (sockets and DDS: netns).
tiki_test(radio_e2e_test NETNS SOURCES radio_e2e_test.cpp LIBS tiki::radio tiki::common)
target_compile_definitions(radio_e2e_test PRIVATE TIKI_RADIO_BIN="$<TARGET_FILE:tiki-radio>")
add_dependencies(radio_e2e_test tiki-radio)

# The serial and grSim backends and HALT, against firmware/protocol's golden frames.
tiki_test(radio_backends_test SOURCES radio_backends_test.cpp LIBS tiki::radio TIMEOUT 60)

# The real tiki-radio's serial backend against a pseudo-terminal playing dongle and robots.
tiki_test(radio_serial_test NETNS SOURCES radio_serial_test.cpp LIBS tiki::radio tiki::common
          TIMEOUT 60)
target_compile_definitions(radio_serial_test PRIVATE TIKI_RADIO_BIN="$<TARGET_FILE:tiki-radio>")
add_dependencies(radio_serial_test tiki-radio)

# grSim's legacy port (tiki-sim has none: the test is the peer) and the real tiki-sim.
tiki_test(radio_grsim_test NETNS SOURCES radio_grsim_test.cpp LIBS tiki::radio tiki::common
          TIMEOUT 60)
target_compile_definitions(radio_grsim_test PRIVATE TIKI_RADIO_BIN="$<TARGET_FILE:tiki-radio>")
add_dependencies(radio_grsim_test tiki-radio)

tiki_test(radio_sim_test NETNS SOURCES radio_sim_test.cpp LIBS tiki::radio tiki::common
          TIMEOUT 60)
target_compile_definitions(radio_sim_test PRIVATE TIKI_RADIO_BIN="$<TARGET_FILE:tiki-radio>"
                           TIKI_SIM_BIN="$<TARGET_FILE:tiki-sim>")
add_dependencies(radio_sim_test tiki-radio tiki-sim)

# The Radio (send tick, staleness, HALT, bounds from physics, health) with a fake link and clock.
tiki_test(radio_service_test SOURCES radio_service_test.cpp LIBS tiki::radio)

# The serial line kept open (reopen, retry period, frames in and out) against a pseudo-terminal.
tiki_test(radio_serial_link_test SOURCES radio_serial_link_test.cpp LIBS tiki::radio TIMEOUT 60)
