# The venue, host 1 of 3 (10.77.0.1): the league's vision and referee in, the world model out. Its
# SSL sockets and DDS use the venue network's port, venue0 (deploy/cyclonedds/venue.xml names the
# three hosts; DESIGN.md: the venue). Our colour and half come from flags for each match, e.g.
#   tiki-launch deploy/stacks/venue-vision.yaml --extra_args \
#     "referee:--our_color=yellow;worldmodel:--our_color=yellow"
name: venue-vision
processes:
  - name: vision
    program: tiki-vision
    args: ["--interface=venue0", "--dds_config={stack_dir}/../cyclonedds/venue.xml"]
  - name: referee
    program: tiki-referee
    args: ["--interface=venue0", "--dds_config={stack_dir}/../cyclonedds/venue.xml"]
  - name: worldmodel
    program: tiki-worldmodel
    args: ["--dds_config={stack_dir}/../cyclonedds/venue.xml"]
