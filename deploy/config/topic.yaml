# tiki-topic: watches tiki's DDS topics: list, echo, hz.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-topic --print_defaults); a test checks they agree.
domain: 0  # -: DDS domain id of the stack to watch
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback)
log_level: warn  # -: trace, debug, info, warn or error (on stderr)
# instance: topic  # -: instance name in a stack (the launcher's process name)
count: 0  # -: echo: exit after this many samples; hz: after this many reports; 0: never
json: false  # -: echo: one compact JSON object per line; list: a JSON array
window: 10  # s: hz: the rate is measured over this much of the past
timeout: 0  # s: echo: give up (exit 1) when --count samples did not come in time; 0: wait
discovery_s: 1  # s: list: how long to wait for discovery at most
