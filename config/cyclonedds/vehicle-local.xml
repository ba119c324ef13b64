<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS profile for the vehicle's own computer: lauvsimd and the
  control software on one machine, nothing on the network. The loopback
  interface only, no multicast, discovery by unicast to 127.0.0.1 (probing
  participant indices 0..32 on it). This is what lauvsimd uses when
  dds.profile is empty; name this file in dds.profile to start from it and
  change it (for example to raise MaxAutoParticipantIndex for more processes).
  The domain id is the daemon's dds.domain (Domain id="any" takes it).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Tracing>
      <Verbosity>none</Verbosity>
    </Tracing>
  </Domain>
</CycloneDDS>
