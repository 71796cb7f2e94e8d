<?xml version="1.0" encoding="UTF-8"?>
<!-- A private Cyclone DDS domain on this machine only: bound to the loopback interface, no
     multicast (lo has none), peers found by unicast on 127.0.0.1. scripts/demo and the
     integration tests run with CYCLONEDDS_URI=file://<this file> and a domain id of their own. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
