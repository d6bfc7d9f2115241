# tiki-decision: world/state, game/referee, pass/map -> decision/intent.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
strength: 10  # -, default 10: ownership strength: the strongest live decider owns the robots
play_without_referee: false  # -, default false: before any referee packet: play (true) or keep the robots halted (false)
field_length: 12  # m, default 12: field length until vision geometry arrives
field_width: 9  # m, default 9: field width until vision geometry arrives
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: decision  # -, default decision: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
