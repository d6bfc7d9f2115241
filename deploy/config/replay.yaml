# tiki-replay: plays a league log back onto the vision and referee multicast.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-replay --print_defaults); a test checks they agree.
file: ""  # path: the log played (the league's format)
speed: 1  # -: times real time; 0: stepwise, one vision frame per line on stdin
vision_group: 224.5.23.2  # IPv4: multicast group of the vision packets
vision_port: 10020  # UDP port: vision port: 10006 for SSL-Vision, 10020 for the simulators
referee_group: 224.5.23.1  # IPv4: multicast group of the referee packets
referee_port: 10003  # UDP port: referee port
interface: lo  # -: network interface the groups are joined and sent on
domain: 0  # -: DDS domain id of our team's stack
# instance: replay  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
