# tiki-record: the league's vision and referee multicast into a league log file.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-record --print_defaults); a test checks they agree.
file: tiki.log  # path: the log written, in the league's format
vision_group: 224.5.23.2  # IPv4: multicast group of the vision packets
vision_port: 10020  # UDP port: vision port: 10006 for SSL-Vision, 10020 for the simulators
referee_group: 224.5.23.1  # IPv4: multicast group of the referee packets
referee_port: 10003  # UDP port: referee port
interface: lo  # -: network interface the groups are joined and sent on
flush_s: 1  # s: how often what was written goes to the file
topics_file: ""  # path: tiki's DDS topics beside the log, in a second file of the league's format (empty: none)
topic_domains: ""  # -: comma-separated DDS domains whose topics go into topics_file
topics: all  # -: comma-separated topic names recorded into topics_file (all: every one)
domain: 0  # -: DDS domain id of our team's stack
# instance: record  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
