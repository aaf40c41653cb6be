#pragma once
// DDS tests use their own domain, derived from the pid, so parallel runs do not meet
// (the Fast DDS blackbox tests' habit, STYLE.md).
#include <unistd.h>

#include <chrono>
#include <functional>
#include <thread>

#include "centibots/services/dds_config.hpp"

namespace centibots::testing_support {

inline int private_domain() { return 1 + static_cast<int>(::getpid() % 200); }

inline DdsConfig private_dds_config() {
  DdsConfig c;
  c.domain_id = private_domain();
  return c;
}

/// Polls `done` until true or `timeout_s` passes; a bounded wait, not a timing assertion.
inline bool eventually(const std::function<bool()>& done, double timeout_s = 20.0,
                       const std::function<void()>& each_round = {}) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (each_round) each_round();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

}  // namespace centibots::testing_support
