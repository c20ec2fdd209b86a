<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS config for tests and for a subscriber on the brick itself: loopback only, no
  multicast (lo usually cannot), unicast discovery of peers on 127.0.0.1. ParticipantIndex auto
  gives each participant a well-known port so peers find each other without multicast; up to
  MaxAutoParticipantIndex+1 processes per domain.
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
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
