#include "filtered_writer.hpp"

#include <algorithm>

namespace centibots {

FilteredWriters::FilteredWriters(Participant& participant) : participant_(participant) {
  publisher_ = participant_.get().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
}

FilteredWriters::~FilteredWriters() {
  if (publisher_ == nullptr) return;
  for (auto* w : writers_) publisher_->delete_datawriter(w);
  participant_.get().delete_publisher(publisher_);
}

dds::DataWriter* FilteredWriters::make(dds::Topic* topic, const std::string& profile) {
  if (publisher_ == nullptr) return nullptr;
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  publisher_->get_datawriter_qos_from_profile(profile, qos);
  // As Participant::make_writer: no data sharing (its segments outlive a SIGKILL), and room
  // for one instance per robot.
  qos.data_sharing().off();
  const int instances = participant_.config().max_robots + 64;
  const int depth = qos.history().depth > 0 ? qos.history().depth : 1;
  qos.resource_limits().max_instances = instances;
  qos.resource_limits().max_samples_per_instance = depth;
  qos.resource_limits().max_samples = instances * depth;
  qos.resource_limits().allocated_samples = std::min(instances * depth, 64);
  // The point of this class: a writer-side filter slot for every robot's reader.
  qos.writer_resource_limits().reader_filters_allocation =
      eprosima::fastrtps::ResourceLimitedContainerConfig(0u, static_cast<std::size_t>(instances), 1u);
  auto* w = publisher_->create_datawriter(topic, qos);
  if (w != nullptr) writers_.push_back(w);
  return w;
}

}  // namespace centibots
