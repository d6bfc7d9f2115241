# A simulated field for rehearsing the venue layout (10.77.0.10, a fourth host): tiki-sim and
# tiki-gc on the venue network as the league's vision and game controller would be, and the
# baseline decider's whole team as the opponent (yellow, on this host's loopback only). The venue
# hosts' radio then drives the simulator instead of the dongle:
#   tiki-launch deploy/stacks/venue-ai.yaml --extra_args \
#     "radio:--backend=sim --sim_address=10.77.0.10 --bind_address=10.77.0.3"
name: venue-field-sim
processes:
  - name: sim
    program: tiki-sim
    args: ["--robots_per_team=11", "--bind_address=10.77.0.10", "--vision_interface=venue0"]
  - name: gc
    program: tiki-gc
    args: ["--interface=venue0", "--sim_address=10.77.0.10", "--bind_address=10.77.0.10",
           "--summary={log_dir}/summary.json", "--end_with_match=true"]
    ends_stack: true
  - name: yellow-vision
    program: tiki-vision
    args: ["--domain=2", "--interface=venue0"]
  - name: yellow-referee
    program: tiki-referee
    args: ["--domain=2", "--interface=venue0", "--our_color=yellow", "--defend_positive_x=true"]
  - name: yellow-worldmodel
    program: tiki-worldmodel
    args: ["--domain=2", "--our_color=yellow", "--defend_positive_x=true"]
  - name: yellow-passsearch
    program: tiki-passsearch
    args: ["--domain=2", "--threads=1", "--directions=64", "--speeds=16", "--run_step=0.2"]
  - name: yellow-decision
    program: tiki-decision-baseline
    args: ["--domain=2"]
  - name: yellow-skills
    program: tiki-skills
    args: ["--domain=2"]
  - name: yellow-radio
    program: tiki-radio
    args: ["--domain=2", "--our_color=yellow", "--sim_address=10.77.0.10", "--bind_address=10.77.0.10"]
