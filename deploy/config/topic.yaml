# tiki-topic: watches tiki's DDS topics (list, echo, hz).
# Every parameter: value  # unit, default: meaning. Flags (--name=value) override this file.
domain: 0  # -, default 0: DDS domain id of the stack to watch
# dds_config: <deploy>/cyclonedds/loopback.xml  # path, default <deploy>/cyclonedds/loopback.xml: Cyclone DDS configuration (the default stays on loopback)
log_level: warn  # -, default warn: trace, debug, info, warn or error (on stderr)
count: 0  # -, default 0: echo: exit after this many samples; hz: after this many reports; 0: never
json: false  # -, default false: echo: one compact JSON object per line; list: a JSON array
window: 10  # s, default 10: hz: the rate is measured over this much of the past
timeout: 0  # s, default 0: echo: give up (exit 1) when --count samples did not come in time; 0: wait
discovery_s: 1  # s, default 1: list: how long to wait for discovery at most
