# The venue, host 3 of 3 (10.77.0.3): the AI laptop with the radio dongle. A primary and a standby
# decider (the stronger live one owns the robots: kill the primary and the standby has them within
# 100 ms), skills, the radio, and the viewer for the coach (http://127.0.0.1:8080 on this laptop).
# Without the GPU box the deciders go on with their own shot search and no passes.
name: venue-ai
processes:
  - name: decision
    program: tiki-decision
    args: ["--strength=10", "--dds_config={stack_dir}/../cyclonedds/venue.xml"]
  - name: decision-standby
    program: tiki-decision
    args: ["--strength=5", "--dds_config={stack_dir}/../cyclonedds/venue.xml"]
  - name: skills
    program: tiki-skills
    args: ["--dds_config={stack_dir}/../cyclonedds/venue.xml"]
  - name: radio
    program: tiki-radio
    args: ["--backend=serial", "--dds_config={stack_dir}/../cyclonedds/venue.xml"]
  - name: viewer
    program: tiki-viewer
    args: ["--dds_config={stack_dir}/../cyclonedds/venue.xml"]
