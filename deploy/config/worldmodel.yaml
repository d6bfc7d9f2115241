# tiki-worldmodel: camera frames -> world/state in our frame.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
our_color: blue  # -, default blue: our team's colour: blue or yellow
defend_positive_x: false  # -, default false: our half until the referee says which one we defend
camera_timeout_s: 0.1  # s, default 0.1: a camera frame older than this (vs the newest) is left out
keep_lost_s: 0.5  # s, default 0.5: how long an object not seen is kept
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: worldmodel  # -, default worldmodel: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
