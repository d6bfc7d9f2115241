# tiki-radio: control/command to the robots (a serial radio dongle speaking firmware/protocol, a
# simulator over the SSL simulation protocol, or grSim's legacy port), radio/feedback back. The
# logic (the Radio: command table, checks, HALT, health; the links; packet encoding) is
# tiki::radio; main.cpp declares the parameters and wires it to DDS and the send timer.
tiki_service(radio SOURCES src/backend.cpp src/command_table.cpp src/sim_backend.cpp
             src/serial_backend.cpp src/grsim_backend.cpp src/serial_port.cpp
             src/link.cpp src/udp_link.cpp src/serial_link.cpp src/radio.cpp src/robot_specs.cpp
             LIBS tiki::common tiki::proto tiki::firmware_protocol PRIVATE_LIBS tiki::protobuf_log)
