<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS profile for the shore side of lauvsim-bridge (docs/shore.md):
  the bridge's shore participant on the vehicle and the shore station's
  console use it, in the shore domain (the bridge's shore_side.domain; Domain
  id="any" takes it). No multicast: discovery by unicast to the listed peers,
  probing participant indices 0..MaxAutoParticipantIndex on each.

  As shipped it is loopback only (interface lo, peer 127.0.0.1), which is
  what the tests and a single-machine try-out need. On a real link:
    - on the vehicle, set NetworkInterface to the radio's interface (by name,
      e.g. name="radio0", or by address="192.168.50.2") and the Peer to the
      shore station's address (e.g. 192.168.50.1);
    - on the shore station, the same file with its own interface and the
      vehicle's address as the Peer.
  The ports are Cyclone's default mapping, without multicast: unicast
  discovery on 7410 + 250 * domain + 2 * index and data on 7411 + 250 *
  domain + 2 * index (index = participant index, 0..9 here): for domain 74,
  UDP 25910..25929 must pass both ends' firewalls.
  SPDPInterval: how often each participant announces itself to the peers
  (and so how soon it re-finds them after the link was down).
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
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <SPDPInterval>5s</SPDPInterval>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Tracing>
      <Verbosity>none</Verbosity>
    </Tracing>
  </Domain>
</CycloneDDS>
