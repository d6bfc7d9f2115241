# The simulated match of deploy/stacks/match.yaml as containers: one service per process, on the
# host's network (the league's multicast and DDS; deploy/container/test.sh runs it inside a private
# network namespace), restarted when it fails, the configuration mounted from deploy/config and the
# match's summary and logs in TIKI_LOG_DIR. The game controller ends the match and is not restarted.
# Keep the processes and their flags as match.yaml has them.
#   TIKI_LOG_DIR=DIR [TIKI_HALF_S=300] podman-compose -f deploy/container/compose.yaml up -d
x-tiki: &tiki
  image: localhost/tiki:latest
  network_mode: host
  restart: on-failure
  volumes:
    - ../config:/opt/tiki/deploy/config:ro
    - ${TIKI_LOG_DIR}:/logs
services:
  sim:
    <<: *tiki
    command: ["tiki-sim", "--robots_per_team=11", "--instance=sim"]
  gc:
    <<: *tiki
    command: ["tiki-gc", "--summary=/logs/summary.json", "--end_with_match=true", "--half_s=${TIKI_HALF_S:-300}", "--half_time_s=${TIKI_HALF_TIME_S:-300}", "--instance=gc"]
    restart: "no"  # the match over, it ends for good
  record:
    <<: *tiki
    command: ["tiki-record", "--file=/logs/match.log", "--topics_file=/logs/match-topics.log", "--topic_domains=1", "--topics=game/referee,decision/debug", "--instance=record"]
  blue-vision:
    <<: *tiki
    command: ["tiki-vision", "--domain=1", "--instance=blue-vision"]
  blue-referee:
    <<: *tiki
    command: ["tiki-referee", "--domain=1", "--our_color=blue", "--defend_positive_x=false", "--instance=blue-referee"]
  blue-worldmodel:
    <<: *tiki
    command: ["tiki-worldmodel", "--domain=1", "--our_color=blue", "--defend_positive_x=false", "--instance=blue-worldmodel"]
  blue-passsearch:
    <<: *tiki
    command: ["tiki-passsearch", "--domain=1", "--threads=1", "--directions=64", "--speeds=16", "--run_step=0.2", "--instance=blue-passsearch"]
  blue-decision:
    <<: *tiki
    command: ["tiki-decision", "--domain=1", "--instance=blue-decision"]
  blue-skills:
    <<: *tiki
    command: ["tiki-skills", "--domain=1", "--instance=blue-skills"]
  blue-radio:
    <<: *tiki
    command: ["tiki-radio", "--domain=1", "--our_color=blue", "--instance=blue-radio"]
  yellow-vision:
    <<: *tiki
    command: ["tiki-vision", "--domain=2", "--instance=yellow-vision"]
  yellow-referee:
    <<: *tiki
    command: ["tiki-referee", "--domain=2", "--our_color=yellow", "--defend_positive_x=true", "--instance=yellow-referee"]
  yellow-worldmodel:
    <<: *tiki
    command: ["tiki-worldmodel", "--domain=2", "--our_color=yellow", "--defend_positive_x=true", "--instance=yellow-worldmodel"]
  yellow-passsearch:
    <<: *tiki
    command: ["tiki-passsearch", "--domain=2", "--threads=1", "--directions=64", "--speeds=16", "--run_step=0.2", "--instance=yellow-passsearch"]
  yellow-decision:
    <<: *tiki
    command: ["tiki-decision-baseline", "--domain=2", "--instance=yellow-decision"]
  yellow-skills:
    <<: *tiki
    command: ["tiki-skills", "--domain=2", "--instance=yellow-skills"]
  yellow-radio:
    <<: *tiki
    command: ["tiki-radio", "--domain=2", "--our_color=yellow", "--instance=yellow-radio"]
