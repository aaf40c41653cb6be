#include "centibots/services/key_filter.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <optional>
#include <string_view>

namespace centibots {
namespace {

using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

template <class Int>
std::optional<Int> parse_int(const char* text) {
  if (text == nullptr) return std::nullopt;
  const std::string_view s(text);
  Int v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<std::vector<std::int32_t>> parse_values(
    const eprosima::fastdds::dds::IContentFilterFactory::ParameterSeq& params) {
  std::vector<std::int32_t> values;
  for (eprosima::fastdds::dds::LoanableCollection::size_type i = 0; i < params.length(); ++i) {
    const auto v = parse_int<std::int32_t>(params[i]);
    if (!v) return std::nullopt;
    values.push_back(*v);
  }
  return values;
}

// CDR encapsulation identifiers (RTPS 2.x, 10.5): the second byte's low bit is little-endian.
constexpr std::size_t kEncapsulationBytes = 4;

}  // namespace

bool KeyFilter::evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const {
  const std::size_t at = kEncapsulationBytes + offset_;
  if (payload.data == nullptr || payload.length < at + sizeof(std::int32_t)) return false;
  std::uint32_t raw = 0;
  std::memcpy(&raw, payload.data + at, sizeof raw);
  const bool little_endian = (payload.data[1] & 0x01) != 0;
  if (!little_endian) raw = __builtin_bswap32(raw);
  const auto value = static_cast<std::int32_t>(raw);
  return std::find(values_.begin(), values_.end(), value) != values_.end();
}

ReturnCode_t KeyFilterFactory::create_content_filter(const char*, const char*,
                                                     const eprosima::fastdds::dds::TopicDataType*,
                                                     const char* filter_expression,
                                                     const ParameterSeq& filter_parameters,
                                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) {
  auto values = parse_values(filter_parameters);
  if (!values) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  auto* existing = static_cast<KeyFilter*>(filter_instance);
  if (filter_expression == nullptr) {  // a parameter update of an existing filter
    if (existing == nullptr) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    existing->set_values(std::move(*values));
    return ReturnCode_t::RETCODE_OK;
  }
  const auto offset = parse_int<std::uint32_t>(filter_expression);
  if (!offset || *offset % 4 != 0) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  delete existing;
  filter_instance = new KeyFilter(*offset, std::move(*values));
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t KeyFilterFactory::delete_content_filter(const char*,
                                                     eprosima::fastdds::dds::IContentFilter* filter_instance) {
  delete static_cast<KeyFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

KeyFilterFactory& key_filter_factory() {
  static KeyFilterFactory factory;
  return factory;
}

}  // namespace centibots
