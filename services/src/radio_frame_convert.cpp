#include "centibots/services/radio_frame_convert.hpp"

#include "centibots/common/radio_addresses.hpp"

namespace centibots {

msg::RadioFrame to_dds_frame(const radio::Frame& f) {
  msg::RadioFrame m;
  m.source(f.source);
  m.destination(f.destination);
  m.kind(f.kind);
  m.sequence_number(f.sequence_number);
  m.sent_time_s(f.sent_time_s);
  m.body(f.body);
  return m;
}

std::optional<radio::Frame> from_dds_frame(const msg::RadioFrame& m) {
  // kAllBaseServices: a frame for every base-station service (robot status, paper 4.2:
  // the dispatchers overhear it); anything below is not an address.
  if (m.source() < 0 || !radio::is_destination(m.destination())) return std::nullopt;
  radio::Frame f;
  f.source = m.source();
  f.destination = m.destination();
  f.kind = m.kind();
  f.sequence_number = m.sequence_number();
  f.sent_time_s = m.sent_time_s();
  f.body = m.body();
  return f;
}

}  // namespace centibots
