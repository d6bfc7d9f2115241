# tiki-decision: decides what every robot of ours does (a decider).
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-decision --print_defaults); a test checks they agree.
strength: 10  # -: ownership strength: the strongest live decider owns the robots
play_without_referee: false  # -: before any referee packet: play (true) or keep the robots halted (false)
domain: 0  # -: DDS domain id of our team's stack
# instance: decision  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -: trace, debug, info, warn or error
