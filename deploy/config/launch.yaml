# tiki-launch: starts a stack, shows its status, restarts what dies.
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
log_dir: ""  # path, default "": folder for <process>.log files; empty: build/logs/<stack name>
table_period_s: 5  # s, default 5: how often the status table is printed
duration: 0  # s, default 0: stop the stack after this long; 0: run until Ctrl-C
stop_grace_s: 3  # s, default 3: how long processes get to exit after SIGTERM before SIGKILL
domain: 0  # -, default 0: DDS domain id of our team's stack
# instance: launch  # -, default launch: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: info  # -, default info: trace, debug, info, warn or error
