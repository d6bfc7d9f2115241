# tiki-viewer: a web page with the live field, the searches and the decisions of one team.
# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.
# Made from the declarations (tiki-viewer --print_defaults); a test checks they agree.
address: 127.0.0.1  # -: the address the page is served on (loopback unless a venue says otherwise)
port: 8080  # -: the page's TCP port
log: ""  # path: a recorded match (the league's log) shown instead of the live topics
topics_log: ""  # path: tiki's topics file beside that log (decisions, maps)
our_color: blue  # -: whose view of the log: blue or yellow
# physics: <deploy>/config/physics.yaml  # path: the shared physics parameters (ball, robot classes): the ball and robots for rebuilding a log's world
domain: 0  # -: DDS domain id of our team's stack
# instance: viewer  # -: instance name, unique per process (a standby needs its own)
# dds_config: <deploy>/cyclonedds/loopback.xml  # path: Cyclone DDS configuration (the default stays on loopback); several files, comma-separated, are merged in order (a venue's network, then DDS Security)
log_level: info  # -: trace, debug, info, warn or error
