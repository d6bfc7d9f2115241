# tiki-skills: turns every robot's intent into velocity commands.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-skills --print_defaults); a test checks they agree.
max_angular: 6  # rad/s: turn rate limit (live)
intent_timeout: 0.5  # s: an intent older than this is not followed: the robot stops
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes)
domain: 0  # -: DDS domain id of our team's stack
# instance: skills  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -: trace, debug, info, warn or error
