# tiki-vision: SSL-Vision packets from UDP multicast to vision/frame and vision/geometry.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-vision --print_defaults); a test checks they agree.
group: 224.5.23.2  # IPv4: multicast group of the vision packets
port: 10020  # UDP port: vision port: 10006 for SSL-Vision, 10020 for the simulators
interface: lo  # -: network interface to join the group on
source_timeout_s: 1  # s: the vision source followed silent this long: another sender may take over
domain: 0  # -: DDS domain id of our team's stack
# instance: vision  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
