# tiki-vision: SSL-Vision packets -> vision/frame, vision/geometry.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
group: 224.5.23.2  # IPv4, default 224.5.23.2: multicast group of the vision packets
port: 10020  # UDP port, default 10020: vision port: 10006 for SSL-Vision, 10020 for the simulators
interface: lo  # -, default lo: network interface to join the group on
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: vision  # -, default vision: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
