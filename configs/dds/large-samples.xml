<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS config for bricks that publish large samples (Draco geometry blobs up to ~2 MB).
  With default socket buffers a 2 MB sample is ~35 fragments larger than the kernel's receive
  buffer, so fragments are dropped and the sample stalls on retransmits. Buffers of 8 MB hold
  several such samples; the kernel caps SO_RCVBUF at net.core.rmem_max, so raise that too
  (sysctl -w net.core.rmem_max=8388608). Cyclone asks for max and accepts no less than min.
  Interfaces: Cyclone picks the first multicast-capable interface; set NetworkInterface for a
  brick with several.
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
    <General>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Internal>
      <SocketReceiveBufferSize min="2MB" max="8MB"/>
      <SocketSendBufferSize min="1MB" max="8MB"/>
      <Watermarks>
        <WhcHigh>2MB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
