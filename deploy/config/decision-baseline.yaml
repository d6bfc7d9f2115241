# tiki-decision-baseline: a baseline decider: chase and shoot, block, keeper on the line.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-decision-baseline --print_defaults); a test checks they agree.
strength: 10  # -: ownership strength: the strongest live decider owns the robots
play_without_referee: false  # -: before any referee packet: play (true) or keep the robots halted (false)
domain: 0  # -: DDS domain id of our team's stack
# instance: decision-baseline  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
