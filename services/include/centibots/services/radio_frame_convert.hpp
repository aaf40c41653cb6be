#pragma once
// RadioFrame <-> radio::Frame, shared by the direct transport and the sim_world relay.
#include <centibots_idl/Radio.h>

#include <optional>

#include "centibots/common/radio.hpp"

namespace centibots {

msg::RadioFrame to_dds_frame(const radio::Frame& f);
/// nullopt when the sample cannot be a frame (negative source, kind out of range).
std::optional<radio::Frame> from_dds_frame(const msg::RadioFrame& m);

}  // namespace centibots
