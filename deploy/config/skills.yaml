# tiki-skills: decision/intent, world/state -> control/command.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
max_speed: 2.5  # m/s, default 2.5: robot speed limit (live)
max_accel: 3  # m/s^2, default 3: acceleration limit (live)
max_brake: 4  # m/s^2, default 4: braking deceleration (live)
max_angular: 6  # rad/s, default 6: turn rate limit (live)
intent_timeout: 0.5  # s, default 0.5: an intent older than this is not followed: the robot stops
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: skills  # -, default skills: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
