#pragma once
// Typed failures of the SPARE pipeline and the cancel hook its long steps poll.
#include <functional>
#include <string>

namespace centibots::spare {

struct SpareError {
  enum class Kind {
    kEmptyMap,       ///< the grid has no cells
    kNoFreeSpace,    ///< nothing the robot fits in: check robot_radius_m and the map
    kStartNotFree,   ///< the start / command centre is outside the free space
    kOoiNotFree,     ///< the OOI position is outside the free space
    kNoGraph,        ///< the skeleton gave no usable vertex (map too small or too cluttered)
    kBadRequest,     ///< inconsistent parameters (e.g. protect without an OOI)
    kCancelled,      ///< the cancel callback asked to stop
  };
  Kind kind = Kind::kBadRequest;
  std::string message;
};

/// Polled between steps; returning true stops the work with kCancelled.
using CancelFn = std::function<bool()>;

}  // namespace centibots::spare
