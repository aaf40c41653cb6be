<?xml version="1.0" encoding="UTF-8" ?>
<!-- The Discovery Server's participant (scripts/launch: fast-discovery-server -x this file).
     Its command line still sets the id, address and port. What this adds is the UDP receive
     buffer: with the OS default (208 KiB) the server's socket dropped about 9,000 datagrams
     while 200 robots started (/proc/net/udp, issue 2), and every lost discovery message
     waited for a resend, so the last robots joined up to 9 s late. Loopback UDP only, like
     the clients (DDS_NOTES pitfall 4); the clients use no shared memory (dds.shared_memory). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>centibots_ds_udp</transport_id>
        <type>UDPv4</type>
        <receiveBufferSize>4194304</receiveBufferSize>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="centibots_discovery_server" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
        </builtin>
        <userTransports><transport_id>centibots_ds_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
