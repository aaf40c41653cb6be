#pragma once
// DDS tests use their own domain so parallel runs do not meet (the Fast DDS blackbox tests'
// habit, STYLE.md). The domain starts from the pid and is claimed with a lock file held for
// the test's lifetime: two tests whose pids agree modulo the domain count cannot share one.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <memory>
#include <stdexcept>

#include "centibots/services/dds_config.hpp"
#include "centibots/services/participant.hpp"

namespace centibots::testing_support {

inline int private_domain() {
  static const int domain = [] {
    constexpr int kDomains = 200;
    const int first = static_cast<int>(::getpid() % kDomains);
    for (int k = 0; k < kDomains; ++k) {
      const int d = 1 + (first + k) % kDomains;
      const std::string lock = "/tmp/centibots-test-domain-" + std::to_string(d) + ".lock";
      const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock lives with us
      ::close(fd);
    }
    return 1 + first;  // every domain busy: fall back to the pid's
  }();
  return domain;
}

/// A Discovery Server port of the test's own: `base` plus an offset from its domain.
inline int private_ds_port(int base) { return base + private_domain(); }

inline DdsConfig private_dds_config() {
  DdsConfig c;
  c.domain_id = private_domain();
  return c;
}

/// A participant on the test's private domain; a test cannot go on without it.
inline std::unique_ptr<Participant> private_participant(const std::string& name) {
  auto p = Participant::create(private_dds_config(), name);
  if (!p) throw std::runtime_error(p.error());
  return std::move(p).value();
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
