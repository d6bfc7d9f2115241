# tiki-referee: game controller packets -> game/referee.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
group: 224.5.23.1  # IPv4, default 224.5.23.1: multicast group of the referee packets
port: 10003  # UDP port, default 10003: referee port
interface: lo  # -, default lo: network interface to join the group on
our_color: blue  # -, default blue: our team's colour: blue or yellow
defend_positive_x: false  # -, default false: our half until the game controller says (blue_team_on_positive_half)
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: referee  # -, default referee: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
