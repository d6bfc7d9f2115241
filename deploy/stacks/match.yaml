# A whole simulated match on one host: tiki-sim stands in for the field and tiki-gc for the game
# controller (both on domain 0); the blue and yellow stacks run on DDS domains 1 and 2, as
# independent as two teams at a venue. tiki-gc writes the match summary at the end of the match,
# and the stack stops with it.
# Eighteen processes share this machine with 11 robots a side (Division A), every loop at its rate:
# each pass search runs one thread on a lighter grid than the paper's (deploy/config/passsearch.yaml
# holds the full one, for a team's GPU box).
name: match
processes:
  - name: sim
    program: tiki-sim
    args: ["--robots_per_team=11"]  # Division A
  - name: gc
    program: tiki-gc
    args: ["--summary={log_dir}/summary.json", "--end_with_match=true"]
    ends_stack: true  # the match over, the stack stops
  # The match's vision and referee in the league's log format, and beside it blue's referee state
  # and decisions (what was chosen and why; about 0.1 MB/s: every topic of both teams is 1.8 MB/s)
  - name: record
    program: tiki-record
    args: ["--file={log_dir}/match.log", "--topics_file={log_dir}/match-topics.log", "--topic_domains=1",
           "--topics=game/referee,decision/debug"]
  # --- blue team, DDS domain 1 ------------------------------------------------------------
  # Blue's field as a web page: http://127.0.0.1:8080 from inside the stack's network namespace
  # (it costs nothing while no page watches)
  - name: blue-viewer
    program: tiki-viewer
    args: ["--domain=1"]
  - name: blue-vision
    program: tiki-vision
    args: ["--domain=1"]
  - name: blue-referee
    program: tiki-referee
    args: ["--domain=1", "--our_color=blue", "--defend_positive_x=false"]
  - name: blue-worldmodel
    program: tiki-worldmodel
    args: ["--domain=1", "--our_color=blue", "--defend_positive_x=false"]
  - name: blue-passsearch
    program: tiki-passsearch
    args: ["--domain=1", "--threads=1", "--directions=64", "--speeds=16", "--run_step=0.2"]
  - name: blue-decision
    program: tiki-decision
    args: ["--domain=1"]
  - name: blue-skills
    program: tiki-skills
    args: ["--domain=1"]
  - name: blue-radio
    program: tiki-radio
    args: ["--domain=1", "--our_color=blue"]
  # --- yellow team, DDS domain 2 ------------------------------------------------------------
  - name: yellow-vision
    program: tiki-vision
    args: ["--domain=2"]
  - name: yellow-referee
    program: tiki-referee
    args: ["--domain=2", "--our_color=yellow", "--defend_positive_x=true"]
  - name: yellow-worldmodel
    program: tiki-worldmodel
    args: ["--domain=2", "--our_color=yellow", "--defend_positive_x=true"]
  - name: yellow-passsearch
    program: tiki-passsearch
    args: ["--domain=2", "--threads=1", "--directions=64", "--speeds=16", "--run_step=0.2"]
  - name: yellow-decision  # the baseline decider: tiki's opponent in the rig
    program: tiki-decision-baseline
    args: ["--domain=2"]
  - name: yellow-skills
    program: tiki-skills
    args: ["--domain=2"]
  - name: yellow-radio
    program: tiki-radio
    args: ["--domain=2", "--our_color=yellow"]
