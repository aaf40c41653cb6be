#pragma once
// Our content filter: a reader accepts a sample when one 32-bit integer field at a fixed
// offset of its CDR encoding (a robot id, a radio receiver) equals one of the filter's
// parameters. It replaces Fast DDS 2.9's SQL filter, which deserializes every sample into
// DynamicData for every matched reader and throws and catches std::invalid_argument while
// doing so: measured with perf at 30 robots, 55 % of sim_world's CPU went there, and the cost
// grows as robots x samples. This one reads four bytes.
//
// Every participant registers the factory (Participant::create), so the writer side filters
// too: a frame for robot 7 is sent to robot 7 only, never to the other 199.
#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <cstdint>
#include <vector>

namespace centibots {

/// The filter class name given to create_contentfilteredtopic.
inline constexpr const char* kKeyFilterClass = "CENTIBOTS_INT32_IN";

// Fast DDS's filter interfaces have no virtual destructor; ours are final and always deleted
// through their own type (the factory downcasts), so the warning does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"

/// Accepts samples whose int32 at `offset` bytes into the CDR body (after the 4-byte
/// encapsulation header) is one of `values`.
class KeyFilter final : public eprosima::fastdds::dds::IContentFilter {
 public:
  KeyFilter(std::uint32_t offset, std::vector<std::int32_t> values)
      : offset_(offset), values_(std::move(values)) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& info,
                const GUID_t& reader) const override;
  void set_values(std::vector<std::int32_t> values) { values_ = std::move(values); }
  [[nodiscard]] std::uint32_t offset() const { return offset_; }

 private:
  std::uint32_t offset_;
  std::vector<std::int32_t> values_;
};

/// Expression: the field's byte offset in decimal ("0" for a leading key, "4" for the second
/// long); parameters: the accepted values in decimal. Anything else is RETCODE_BAD_PARAMETER.
class KeyFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

#pragma GCC diagnostic pop

/// The process-wide factory (stateless; the filters own their parameters).
KeyFilterFactory& key_filter_factory();

}  // namespace centibots
