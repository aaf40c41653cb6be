#pragma once
// Writers of the per-robot topics (body state, laser, camera, radio deliveries), whose every
// reader is one robot's content filter. Fast DDS filters on the writer side for at most
// writer_resource_limits.reader_filters_allocation.maximum readers, 32 by default; every
// reader past that receives every sample and filters it itself. At 200 robots that meant
// each body state woke about 170 robot processes (measured: 200 robots used 1.3 cores, and
// sim_world's main thread waited in the run queue 75 % of the time). These writers keep a
// filter slot for every robot the run is sized for.
// TODO(lead): the same two lines belong in Participant::make_writer (services/, not this
// change's files); then this class can go.
#include <string>
#include <vector>

#include "centibots/services/participant.hpp"

namespace centibots {

class FilteredWriters {
 public:
  explicit FilteredWriters(Participant& participant);
  ~FilteredWriters();
  FilteredWriters(const FilteredWriters&) = delete;
  FilteredWriters& operator=(const FilteredWriters&) = delete;

  /// A writer with the XML profile's QoS, sized like Participant::make_writer, filtering on
  /// the writer side for max_robots + 64 readers. Deleted with this object.
  dds::DataWriter* make(dds::Topic* topic, const std::string& profile);

 private:
  Participant& participant_;
  dds::Publisher* publisher_ = nullptr;
  std::vector<dds::DataWriter*> writers_;
};

}  // namespace centibots
