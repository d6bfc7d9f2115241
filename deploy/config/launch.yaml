# tiki-launch: starts a stack of tiki processes, shows their status, restarts those that die.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-launch --print_defaults); a test checks they agree.
log_dir: ""  # path: folder for <process>.log files; empty: build/logs/<stack name>
table_period_s: 5  # s: how often the status table is printed
duration: 0  # s: stop the stack after this long; 0: run until Ctrl-C
stop_grace_s: 3  # s: how long processes get to exit after SIGTERM before SIGKILL
extra_args: ""  # -: arguments added to processes for this run: NAME:ARG ARG...[;NAME:ARG...]
without: ""  # -: processes of the stack left out for this run, comma-separated names (e.g. sim: another simulator stands in for tiki-sim)
domain: 0  # -: DDS domain id of our team's stack
# instance: launch  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
