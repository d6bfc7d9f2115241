# tiki-referee: game controller packets from UDP multicast to game/referee.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-referee --print_defaults); a test checks they agree.
group: 224.5.23.1  # IPv4: multicast group of the referee packets
port: 10003  # UDP port: referee port
interface: lo  # -: network interface to join the group on
our_color: blue  # -: our team's colour: blue or yellow
defend_positive_x: false  # -: our half until the game controller says (blue_team_on_positive_half)
source_timeout_s: 5  # s: the game controller followed silent this long: another may take over
domain: 0  # -: DDS domain id of our team's stack
# instance: referee  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
