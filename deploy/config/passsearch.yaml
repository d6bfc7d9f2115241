# tiki-passsearch: world/state -> pass/map.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
shard: 0/1  # K/N, default 0/1: this process's share of the search out of N
# physics: <deploy>/config/physics.yaml  # path, default <deploy>/config/physics.yaml: the shared physics parameters (ball, robot classes)
arrival_speed: 1.5  # m/s, default 1.5: ball speed wanted at the receiver (live)
min_margin: 0.2  # s, default 0.2: how much earlier a teammate must be (live)
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: passsearch  # -, default passsearch: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
