#pragma once
// One writer per receiver on that receiver's own topic (topics::receiver_topic): how
// sim_world sends each robot its body samples and each radio its deliveries. Writers are
// created on first use (or ahead with open(), when a robot says hello, so it has matched by
// the time the first sample goes) and live as long as the set: a dead robot's writers
// simply have no reader left, and a restarted robot matches them again.
#include <map>
#include <mutex>
#include <string>

#include "centibots/services/participant.hpp"
#include "centibots/services/topic_names.hpp"

namespace centibots {

template <class PubSubType>
class ReceiverWriters {
 public:
  ReceiverWriters(Participant& participant, const char* base_topic, std::string profile)
      : participant_(participant), base_topic_(base_topic), profile_(std::move(profile)) {}
  ~ReceiverWriters() {
    std::lock_guard lock(mutex_);
    for (auto& [receiver, writer] : writers_) participant_.delete_writer(writer);
  }
  ReceiverWriters(const ReceiverWriters&) = delete;
  ReceiverWriters& operator=(const ReceiverWriters&) = delete;

  /// Creates `receiver`'s writer if it has none yet; nullptr when DDS refused it.
  dds::DataWriter* open(int receiver) {
    std::lock_guard lock(mutex_);
    if (auto it = writers_.find(receiver); it != writers_.end()) return it->second;
    auto* topic = participant_.template topic<PubSubType>(topics::receiver_topic(base_topic_, receiver));
    // One receiver per topic: a single instance, so history sized for one.
    auto* writer = topic != nullptr ? participant_.make_writer(topic, profile_, nullptr, 1) : nullptr;
    if (writer != nullptr) writers_[receiver] = writer;
    return writer;
  }
  /// Writes `sample` (a fastddsgen type) to `receiver`; false when it has no writer.
  bool write(int receiver, void* sample) {
    auto* writer = open(receiver);
    return writer != nullptr && writer->write(sample);
  }
  [[nodiscard]] std::size_t size() const {
    std::lock_guard lock(mutex_);
    return writers_.size();
  }

 private:
  Participant& participant_;
  const char* base_topic_;
  std::string profile_;
  mutable std::mutex mutex_;
  std::map<int, dds::DataWriter*> writers_;
};

}  // namespace centibots
