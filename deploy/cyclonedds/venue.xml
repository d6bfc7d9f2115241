<?xml version="1.0" encoding="UTF-8"?>
<!-- tiki's Cyclone DDS configuration at a venue: the team's own hosts on the venue network
     (deploy/stacks/venue-*.yaml). Every team shares that network, so discovery never multicasts:
     each participant looks for the others at the three hosts' addresses below (its own host's
     included, for its neighbours there) and nowhere else.
     Edit the addresses to the ones your hosts have. The interface on the venue network is called
     venue0 on every host, as the venue stacks' SSL sockets call it too (rename the port, e.g. with
     `ip link set enp3s0 name venue0` or a systemd .link file). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="venue0" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <Peers>
        <Peer address="10.77.0.1" />  <!-- vision host: vision, referee, world model -->
        <Peer address="10.77.0.2" />  <!-- GPU box: the pass-search shards -->
        <Peer address="10.77.0.3" />  <!-- AI laptop: deciders, skills, radio -->
      </Peers>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- Each host runs fewer DDS processes than this; a peer is asked on each index's port. -->
      <MaxAutoParticipantIndex>24</MaxAutoParticipantIndex>
      <!-- A process, or a host whose link is cut, is noticed by the others within a second. -->
      <LeaseDuration>1s</LeaseDuration>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
