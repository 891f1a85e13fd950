<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS (2.14) profile catkinpy sets for its CLI and every node it starts,
  through FASTRTPS_DEFAULT_PROFILES_FILE (unless the user set a profile).
  Measured by benchmarks/bench_transport.py; figures in the commit message.

  Transports: the built-in set (SHM + UDPv4) rebuilt explicitly, because a
  profile that only adds a descriptor would drop UDPv4 (other hosts, and
  discovery traffic) or SHM. The shared-memory segment is 16 MB instead of
  512 KB, so a 640x480 rgb8 frame (900 KB) goes through shared memory
  instead of falling back to fragmented UDP (median latency ~14 ms → ~4 ms).

  Discovery: more and faster initial announcements, so a fresh process
  (a node, or `catkinpy node list`) finds the others without waiting for
  the next periodic announcement (every 3 s by default), and a 1 s
  announcement period with a 10 s lease, so a lost first exchange costs
  at most ~1 s and a killed node leaves the graph after 10 s instead of 20 s.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>catkinpy_shm</transport_id>
        <type>SHM</type>
        <segment_size>16777216</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>catkinpy_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="catkinpy_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>catkinpy_shm</transport_id>
          <transport_id>catkinpy_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <initialAnnouncements>
              <count>10</count>
              <period>
                <sec>0</sec>
                <nanosec>50000000</nanosec>
              </period>
            </initialAnnouncements>
            <leaseDuration>
              <sec>10</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
