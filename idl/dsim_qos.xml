<?xml version="1.0" encoding="UTF-8" ?>
<!--
  dsim's Fast DDS QoS profiles, named by intent. Processes load this file unless given
  another with -qos FILE; a file passed there must define the same profile names.

  Participant: liveliness lease 1 s (announcements every 250 ms), so that a peer that dies
  (kill -9) is noticed about 1 s later and its objects are adopted.

  Writers and readers, per topic (a reader's QoS must be compatible with its writers'):
  - ObjectSpec, ModalState: reliable + transient-local + keep-last 1. A late joiner (another
    sim_node, a renderer, `dsim echo`) gets every object's model and its latest state at once;
    Fast DDS sends transient-local history only to reliable readers. keep-last 1: only the
    newest state of an object matters, a slow reader never holds back a fast writer. The
    writer publishes synchronously: write() sends at once from the stepping thread, so a
    state reaches a viewer without waiting for a wake-up of Fast DDS's sending thread (from
    write to a WebSocket client p99 about 2 ms instead of 4-6 ms on two busy cores, at no cost
    in step time on bench_400 with 3 nodes). share/dsim_qos_async.xml, generated from this file, publishes
    asynchronously: the sending thread packs a step's states into fewer RTPS messages.
  - dsim.state_live: a ModalState reader of the running world only (render_node),
    best-effort + volatile. A moving object's state comes every step, so a lost one is
    replaced by the next instead of being repaired; it spares the reliable protocol's
    per-sample bookkeeping (in Fast DDS 2.9 several system calls per sample on the reader
    side).
  - ModalStateBatch (dsim.state_batch): a node's states of one step in one sample, to the
    other sim_nodes: reliable writer (any reader matches), best-effort + volatile readers
    (the next step replaces a lost batch), keep-last 4 per node and chunk. Written
    synchronously like ModalState; a chunk fits one transport message. A running sim_node
    reads its peers' states only here; it joins with a dsim.state_stream reader of
    ModalState (the latest state of every object at once, fixed ones included) and drops it
    once it hears every peer's batches.
  Resource limits are explicit: Fast DDS's defaults allow only 10 instances (objects). Ownership
  keeps up to 64 claims per object for late joiners (only the newest epoch matters).
  - NodeTiming: reliable + volatile + keep-last 1, automatic liveliness with a 1 s lease: the
    latest progress of each node; the reader's liveliness change is the crash signal. A
    sim_node reads its peers' best effort (the profile's reader with the reliability changed):
    each writes it at least every 50 ms, and the next replaces a lost one.
  - SensorSample, PredictedPose: dsim.sensor_stream, best-effort + volatile + keep-last: a
    tracker sample or a prediction that comes late is worth nothing, the next one replaces
    it; a retransmission would only add latency. Synchronous publishing, for the lowest delay.
  - PredictionEvent: dsim.event_log (reliable, keep-all): every alarm must reach the consumers
    that may have to cancel what they scheduled.
  - Ownership, Command: reliable + transient-local (Ownership) / volatile (Command) +
    keep-all: every offer, hand-over and command must arrive, in order.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- Shared memory with 4 MiB segments (the default 512 KiB overflows when a reader lags
         behind a few steps of 25+ objects), and UDP for other hosts. -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>dsim_shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>dsim_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="dsim.participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>dsim_shm</transport_id>
          <transport_id>dsim_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>1</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Writers announce what they sent every 20 ms (Fast DDS's default is 3 s), so that a
         sample lost in a transport is repaired within a step or two, not seconds later. -->
    <data_writer profile_name="dsim.state_stream">
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>100000</max_samples>
          <max_instances>100000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <!-- Readers keep 8 per object: with several writers on one instance (a migration, or a
         foreign participant) a depth of 1 would let one writer's sample overwrite another's
         before it is taken. -->
    <data_reader profile_name="dsim.state_stream">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>80000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <data_reader profile_name="dsim.state_live">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>80000</max_samples>
          <max_instances>10000</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="dsim.state_batch">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>8</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="dsim.state_batch">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>16384</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="dsim.sensor_stream">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>1024</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="dsim.sensor_stream">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>1024</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="dsim.node_timing">
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1000</max_samples>
          <max_instances>1000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="dsim.node_timing">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1000</max_samples>
          <max_instances>1000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <data_writer profile_name="dsim.event_log">
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>262144</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="dsim.event_log">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>262144</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="dsim.command">
      <times><heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod></times>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>10000</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="dsim.command">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>10000</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
