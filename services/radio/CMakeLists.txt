# tiki-radio: control/command to the robots (here: a simulator over the SSL simulation protocol),
# radio/feedback back. The logic (command table, checks, packet encoding) is tiki::radio; main.cpp
# wires it to DDS, the UDP socket and the send timer.
tiki_service(radio SOURCES src/backend.cpp src/command_table.cpp src/sim_backend.cpp
             LIBS tiki::common tiki::proto)
