<?xml version="1.0" encoding="UTF-8"?>
<!-- tiki's default Cyclone DDS configuration: loopback only. Discovery and data stay on `lo`
     (multicast forced on, since Cyclone turns it off on loopback by default). A venue names its
     real interfaces in a config of its own (deploy/cyclonedds/). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true" />
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>200</MaxAutoParticipantIndex>
      <!-- A process that dies is noticed by the others within a second. -->
      <LeaseDuration>1s</LeaseDuration>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
