<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS (2.14) profile catkinpy sets for its CLI and every node it starts,
  through FASTRTPS_DEFAULT_PROFILES_FILE (unless the user set a profile).
  Measured by benchmarks/bench_transport.py; figures in the commit message.

  Transports: the built-in set (SHM + UDPv4) rebuilt explicitly, because a
  profile that only adds a descriptor would drop UDPv4 (other hosts, and
  discovery traffic) or SHM. The shared-memory segment is 16 MB instead of
  512 KB, so a 640x480 rgb8 frame (900 KB) goes through shared memory
  instead of falling back to fragmented UDP (median latency measured ~15 ms → ~5 ms).

  Discovery: a fresh process (a node, or `catkinpy node list`) finds the
  others within ~10 ms, or, in 1 try in 5 to 1 in 2 on a busy host, only
  when an existing participant next announces itself: every 3 s by default
  (the ~2.5 s slow cases). Announcing every 0.5 s bounds that wait (20
  tries: slow cases > 1 s 3-6 -> 0, max 2.6-2.9 s -> ~0.5 s), for one small
  packet per participant and peer every 0.5 s. Changing the initial
  announcements (count, period) made no measurable difference, so they keep
  their defaults. The 10 s lease (default 20 s) makes a killed node leave the
  graph sooner; it must stay well above the announcement period.

  Socket buffers: 4 MiB for sending and receiving on UDPv4 (the kernel's
  default is 208 KiB). A 640x480 rgb8 frame is 900 KB, 14 fragments of 64 KB
  arriving at once: with BEST_EFFORT and the default buffer, a subscriber on
  another machine lost 40-53% of 30 Hz frames (measured across a veth pair
  between two network namespaces, tests/integration/test_two_hosts.py), none
  with 4 MiB. What counts is the receiver's buffer, so a robot's plain ROS 2
  camera also reaches catkinpy's subscribers without loss. Linux caps the
  request at net.core.rmem_max / wmem_max (`catkinpy doctor` checks them).

  On the wire (what a plain ROS 2 participant on the other side sees): only
  the participant announcement every 0.5 s instead of 3 s, and the 10 s
  lease it carries instead of 20 s. Transports, locators, ports, QoS and
  message formats are Fast DDS's defaults, so plain ROS 2 nodes and these
  discover each other and exchange topics, services and parameters
  (docs/multi-machine.md); segment size, buffers and the log stay local.
  Under ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST rmw_fastrtps adds its own
  SHM and UDPv4 transports to these two (discovery then runs on UDPv4 only,
  to 127.0.0.1's 32 participant ports) and each datagram goes out twice.
  A LOCALHOST profile without the UDPv4 descriptor was measured: 8 idle
  nodes used the same CPU (19-23 ticks in 10 s either way) and a new
  node was seen no sooner beyond the noise (medians 0.43-0.50 s against
  0.49 s), so one profile serves both ranges.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!--
    Fast DDS prints its own errors and warnings on stdout by default, where they
    mix with what catkinpy's commands print (rostopic echo | ... pipelines) and
    with a node's output: send warnings and errors to stderr instead.
  -->
  <log>
    <use_default>FALSE</use_default>
    <consumer>
      <class>StdoutErrConsumer</class>
      <property>
        <name>stderr_threshold</name>
        <value>Log::Kind::Warning</value>
      </property>
    </consumer>
  </log>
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
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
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
            <leaseDuration>
              <sec>10</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
