#pragma once
// The participant factory: one DomainParticipant per process, QoS from the XML profiles,
// then what the run's DdsConfig decides (ids, Discovery Server, loopback UDP, limits).
// RAII: the destructor deletes every contained entity and the participant, which also
// removes the participant's shared-memory files (DDS_NOTES pitfall 5).
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "centibots/common/expected.hpp"
#include "centibots/services/dds_config.hpp"

namespace centibots {

namespace dds = eprosima::fastdds::dds;

class Participant {
 public:
  /// Creates the participant; the error says what failed (profile file, port, ...).
  static Expected<std::unique_ptr<Participant>, std::string> create(const DdsConfig& config,
                                                                    const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds::DomainParticipant& get() { return *participant_; }
  const DdsConfig& config() const { return config_; }

  /// The topic `name` of type T (a fastddsgen PubSubType), created on first use.
  template <class PubSubType>
  dds::Topic* topic(const std::string& name) {
    std::lock_guard lock(mutex_);
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    auto* pubsub = new PubSubType();
    // No TypeObject in discovery (the types are generated without -typeobject; our key
    // filter reads bytes): sent, Fast DDS 2.9 crashes building dynamic types of bounded
    // sequences (PDP::check_and_notify_type_discovery).
    pubsub->auto_fill_type_object(false);
    pubsub->auto_fill_type_information(false);
    dds::TypeSupport type(pubsub);
    type.register_type(participant_);
    auto* t = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    topics_[name] = t;
    return t;
  }
  /// A content filter on a topic: samples whose int32 field at `field_offset` bytes into the
  /// CDR body (0: the leading key) is one of `values` (see key_filter.hpp for why not SQL).
  dds::ContentFilteredTopic* filtered_topic(dds::Topic* topic, const std::string& name,
                                            std::uint32_t field_offset,
                                            const std::vector<std::int32_t>& values);

  /// A writer with the XML profile's QoS; resource limits sized for `max_instances_hint`
  /// instances (-1: every robot plus the base services, for a keyed topic).
  dds::DataWriter* make_writer(dds::Topic* topic, const std::string& profile,
                               dds::DataWriterListener* listener = nullptr, int max_instances_hint = -1);
  /// A reader with the XML profile's QoS and resource limits sized for the team.
  dds::DataReader* make_reader(dds::TopicDescription* topic, const std::string& profile,
                               dds::DataReaderListener* listener = nullptr,
                               int max_instances_hint = -1);
  void delete_writer(dds::DataWriter* w);
  void delete_reader(dds::DataReader* r);

 private:
  Participant(DdsConfig config, dds::DomainParticipant* p);
  DdsConfig config_;
  dds::DomainParticipant* participant_;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, dds::Topic*> topics_;
};

/// The shipped QoS profile file (config/qos/centibots_qos.xml in the source tree).
std::string default_qos_profiles_file();

}  // namespace centibots
