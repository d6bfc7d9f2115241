# tiki-radio: control/command to the robots (a serial radio dongle speaking firmware/protocol, a
# simulator over the SSL simulation protocol, or grSim's legacy port), radio/feedback back. The
# logic (command table, checks, HALT, packet encoding) is tiki::radio; main.cpp wires it to DDS,
# the UDP socket or serial line and the send timer.
tiki_service(radio SOURCES src/backend.cpp src/command_table.cpp src/sim_backend.cpp
             src/serial_backend.cpp src/grsim_backend.cpp src/serial_port.cpp
             LIBS tiki::common tiki::proto tiki::firmware_protocol)
