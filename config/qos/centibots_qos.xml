<?xml version="1.0" encoding="UTF-8" ?>
<!-- QoS of every centibots endpoint, in one file (STYLE.md, "Names live in one place").
     The participant factory applies what the run's config decides on top of these:
     participant id, Discovery Server client, loopback-only UDP, reader resource limits
     sized for the number of robots. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="centibots_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>20</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Payload memory (historyMemoryPolicy): Fast DDS's default preallocates every history
         slot at the type's largest serialized size (up to 64 slots per endpoint); for an
         announcement (unbounded strings, about 27 KB at most), a radio frame (8 KB body) or
         a waypoint list (16 KB) that was most of a robot process's heap, though real samples
         are a few hundred bytes. DYNAMIC_REUSABLE takes payloads as samples come and reuses
         them (issue 2: rss_mb_median <= 20 per robot). -->

    <!-- Service heartbeats: lossy by design, the registry's lease tolerates lost samples.
         Best effort keeps 200 heartbeat writers from costing acknowledgements. -->
    <data_writer profile_name="announcement_writer">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="announcement_reader">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- The sim clock: only the newest sample matters. -->
    <data_writer profile_name="clock_writer">
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="clock_reader">
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <!-- Pause / resume / factor requests to sim_world: reliable so that none is lost,
         volatile so that a sim_world started later does not replay an old pause. -->
    <data_writer profile_name="sim_control_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="sim_control_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
    </data_reader>

    <!-- Radio frames: the radio is lossy in the model (sim_world decides what is lost);
         the DDS hop underneath must not add its own losses, so it is reliable. -->
    <data_writer profile_name="radio_writer">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="radio_reader">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- The command center's wired network: reliable, and payload memory taken as needed
         (a map or a placement can be hundreds of kilobytes; preallocating that for every
         history slot would cost every base service megabytes). -->
    <data_writer profile_name="wired_writer">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="wired_reader">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- The fused map: the newest grid, kept for late joiners; payload memory taken as
         needed (a map is up to MAP_MAX_CELL_BYTES). -->
    <data_writer profile_name="map_grid_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="map_grid_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- sim_world's end of the uplink: every robot's frames into one reader; deep enough
         that a flood is queued and dropped by the radio model, not by DDS. -->
    <data_reader profile_name="radio_uplink_reader">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4096</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Body commands: each robot's latest command per key; reliable so that a waypoint list
         is never silently lost on the way to sim_world. -->
    <data_writer profile_name="body_command_writer">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="body_command_reader">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <!-- Body state, laser, camera: the newest sample of each robot is what counts. -->
    <data_writer profile_name="body_state_writer">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="body_state_reader">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="ground_truth_writer">
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="ground_truth_reader">
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
