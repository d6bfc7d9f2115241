# The venue, host 2 of 3 (10.77.0.2): the GPU box. Two pass-search shards, each half of the
# directions, blocks and zones on the same card (CUDA when the card is there, all cores when not);
# the deciders merge what answers, so one shard down only removes its half.
name: venue-gpu
processes:
  - name: passsearch-0
    program: tiki-passsearch
    args: ["--shard=0/2", "--dds_config={stack_dir}/../cyclonedds/venue.xml"]
  - name: passsearch-1
    program: tiki-passsearch
    args: ["--shard=1/2", "--dds_config={stack_dir}/../cyclonedds/venue.xml"]
