#include "centibots/services/participant.hpp"

#include "centibots/services/key_filter.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <filesystem>

namespace centibots {

namespace {
using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

std::mutex g_profiles_mutex;
std::string g_loaded_profiles;

std::string load_profiles(const std::string& file) {
  std::lock_guard lock(g_profiles_mutex);
  if (g_loaded_profiles == file) return {};
  if (!std::filesystem::exists(file)) return "QoS profile file not found: " + file;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK) {
    return "QoS profile file could not be parsed: " + file;
  }
  g_loaded_profiles = file;
  return {};
}

void apply_discovery_server(const DiscoveryServerAddress& ds, dds::DomainParticipantQos& qos) {
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  auto& disc = qos.wire_protocol().builtin.discovery_config;
  disc.discoveryProtocol = DiscoveryProtocol_t::CLIENT;
  eprosima::fastdds::rtps::RemoteServerAttributes server;
  eprosima::fastdds::rtps::get_server_client_default_guidPrefix(ds.server_id, server.guidPrefix);
  Locator_t locator;
  IPLocator::setIPv4(locator, ds.ip);
  locator.port = static_cast<std::uint32_t>(ds.port);
  server.metatrafficUnicastLocatorList.push_back(locator);
  disc.m_DiscoveryServers.push_back(server);
}

void apply_transports(const DdsConfig& c, dds::DomainParticipantQos& qos) {
  qos.transport().use_builtin_transports = false;
  if (c.shared_memory) {
    auto shm = std::make_shared<SharedMemTransportDescriptor>();
    // Smaller than the 0.5 MiB default: our samples are small and a robot process
    // should stay light (issue 2 target: RSS <= 20 MB per robot).
    shm->segment_size(256 * 1024);
    qos.transport().user_transports.push_back(shm);
  }
  auto udp = std::make_shared<UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = c.udp_interfaces;
  udp->receiveBufferSize = static_cast<std::uint32_t>(c.udp_receive_buffer_bytes);
  qos.transport().user_transports.push_back(udp);
}
}  // namespace

std::string default_qos_profiles_file() { return std::string(CENTIBOTS_CONFIG_DIR) + "/qos/centibots_qos.xml"; }

Expected<std::unique_ptr<Participant>, std::string> Participant::create(const DdsConfig& config,
                                                                        const std::string& name) {
  const std::string file = config.qos_profiles_file.value_or(default_qos_profiles_file());
  if (auto err = load_profiles(file); !err.empty()) return unexpected(err);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("centibots_participant", qos) != ReturnCode_t::RETCODE_OK) {
    return unexpected(file + ": no participant profile 'centibots_participant'");
  }
  qos.name(name);
  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(config.participant_lease_s);
  builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(std::max(0.5, config.participant_lease_s / 6.0));
  builtin.mutation_tries = static_cast<std::uint32_t>(config.participant_id_tries);
  qos.wire_protocol().participant_id = config.participant_id.value_or(-1);
  // Fast DDS preallocates a send buffer of the largest message (64 KB) for every thread that
  // may send: 3 plus one per receiver, 14 in a robot process (0.9 MB, zero-filled). Sends
  // seldom overlap here; two to start with, grown when they do (issue 2: robot RSS).
  qos.allocation().send_buffers.preallocated_number = 2;
  qos.allocation().send_buffers.dynamic = true;
  if (config.discovery_server) apply_discovery_server(*config.discovery_server, qos);
  apply_transports(config, qos);

  auto* p = factory->create_participant(static_cast<dds::DomainId_t>(config.domain_id), qos);
  if (p == nullptr) {
    return unexpected("could not create DDS participant '" + name + "' (domain " +
                      std::to_string(config.domain_id) + ", participant id " +
                      (config.participant_id ? std::to_string(*config.participant_id) : "auto") +
                      "): ports in use or bad transport settings");
  }
  return std::unique_ptr<Participant>(new Participant(config, p));
}

Participant::Participant(DdsConfig config, dds::DomainParticipant* p)
    : config_(std::move(config)), participant_(p) {
  // Registered before any topic, on writers' and readers' participants alike: the writer
  // side filters only with a factory it knows.
  participant_->register_content_filter_factory(kKeyFilterClass, &key_filter_factory());
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::ContentFilteredTopic* Participant::filtered_topic(dds::Topic* topic, const std::string& name,
                                                       std::uint32_t field_offset,
                                                       const std::vector<std::int32_t>& values) {
  std::vector<std::string> parameters;
  for (auto v : values) parameters.push_back(std::to_string(v));
  std::lock_guard lock(mutex_);
  return participant_->create_contentfilteredtopic(name, topic, std::to_string(field_offset), parameters,
                                                   kKeyFilterClass);
}

namespace {
// Keyed endpoints (one instance per robot) need room for every robot plus the base services
// (DDS_NOTES pitfall 1: a keyed reader with the default limits silently ignores most
// writers); a one-receiver topic (receiver_writers.hpp) needs one. Preallocated payloads stay
// few: sim_world keeps hundreds of one-receiver writers, and 64 radio frames of 8 KiB each
// for every one of them would be half a megabyte a robot. Returns the instance count.
int size_history(eprosima::fastdds::dds::ResourceLimitsQosPolicy& limits, int history_depth, int max_instances_hint,
                 int max_robots) {
  const int instances = max_instances_hint > 0 ? max_instances_hint : max_robots + 64;
  const int depth = history_depth > 0 ? history_depth : 1;
  limits.max_instances = instances;
  limits.max_samples_per_instance = depth;
  limits.max_samples = instances * depth;
  limits.allocated_samples = std::min(instances * depth, max_instances_hint > 0 ? 4 : 64);
  return instances;
}
}  // namespace

dds::DataWriter* Participant::make_writer(dds::Topic* topic, const std::string& profile,
                                          dds::DataWriterListener* listener, int max_instances_hint) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  publisher_->get_datawriter_qos_from_profile(profile, qos);
  // Data sharing would give every writer its own /dev/shm segment, which `fastdds shm clean`
  // does not reclaim after a SIGKILL; the shared-memory transport is enough for our sizes.
  qos.data_sharing().off();
  const int instances =
      size_history(qos.resource_limits(), qos.history().depth, max_instances_hint, config_.max_robots);
  // Writer-side filtering is done for at most this many content-filtered readers (Fast DDS
  // default 32); past it every sample for robot 7 also wakes the other 199 robots.
  // Grown as readers match, not preallocated: most writers have no filtered reader.
  qos.writer_resource_limits().reader_filters_allocation =
      eprosima::fastrtps::ResourceLimitedContainerConfig(0u, static_cast<std::size_t>(instances), 1u);
  return publisher_->create_datawriter(topic, qos, listener);
}

dds::DataReader* Participant::make_reader(dds::TopicDescription* topic, const std::string& profile,
                                          dds::DataReaderListener* listener, int max_instances_hint) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  subscriber_->get_datareader_qos_from_profile(profile, qos);
  qos.data_sharing().off();
  size_history(qos.resource_limits(), qos.history().depth, max_instances_hint, config_.max_robots);
  return subscriber_->create_datareader(topic, qos, listener);
}

void Participant::delete_writer(dds::DataWriter* w) {
  if (w != nullptr) publisher_->delete_datawriter(w);
}
void Participant::delete_reader(dds::DataReader* r) {
  if (r != nullptr) subscriber_->delete_datareader(r);
}

}  // namespace centibots
