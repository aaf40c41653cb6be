#pragma once
// The service registry over DDS (the Jini lookup): announcers heartbeat their ServiceInfo;
// registries keep a live view and report joins and leaves. Liveness is the application
// heartbeat (RegistryConfig), not the 20 s participant lease, so a SIGKILLed process leaves
// every view within lease_s (startup_lease_s while it is new). Heartbeats are best effort and
// volatile, so one sent before a registry's reader has matched is lost to it: an announcer
// also publishes when a new reader matches, and once more shortly after (the reader may
// learn of the writer a little later than the writer of the reader), instead of leaving the
// newcomer to wait a heartbeat period.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "centibots/services/participant.hpp"
#include "centibots/services/registry_table.hpp"

namespace centibots {

class ServiceAnnouncer {
 public:
  ServiceAnnouncer(Participant& participant, ServiceInfo info, RegistryConfig config);
  /// Says goodbye (dispose) so views drop this service at once, not after a lease.
  ~ServiceAnnouncer();
  ServiceAnnouncer(const ServiceAnnouncer&) = delete;
  ServiceAnnouncer& operator=(const ServiceAnnouncer&) = delete;

  /// Changes what is announced from the next heartbeat on (e.g. capabilities).
  void update(const std::function<void(ServiceInfo&)>& change);
  [[nodiscard]] ServiceInfo info() const;

 private:
  class MatchListener;
  void run();
  void publish_locked();
  void on_reader_matched();

  Participant& participant_;
  RegistryConfig config_;
  mutable std::mutex mutex_;
  ServiceInfo info_;
  std::unique_ptr<MatchListener> match_listener_;
  dds::DataWriter* writer_ = nullptr;
  std::atomic<bool> stop_{false};
  std::mutex wake_mutex_;  // guards match_publishes_due_
  std::condition_variable wake_;
  /// Extra heartbeats owed to readers that matched: at these steady times.
  std::vector<std::chrono::steady_clock::time_point> match_publishes_due_;
  std::thread thread_;
};

class ServiceRegistry {
 public:
  using OnChange = std::function<void(const RegistryChange&)>;
  ServiceRegistry(Participant& participant, RegistryConfig config, OnChange on_change = {});
  ~ServiceRegistry();
  ServiceRegistry(const ServiceRegistry&) = delete;
  ServiceRegistry& operator=(const ServiceRegistry&) = delete;

  [[nodiscard]] std::vector<RegistryEntry> list() const;
  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] bool contains(const std::string& key) const;
  /// Seconds on the registry's steady clock (the clock of RegistryEntry times).
  static double steady_now_s();

 private:
  class Listener;
  /// `reader` is the listener's: reader_ is not yet set while create_datareader matches
  /// writers that already heartbeat (a listener may fire before it returns).
  void on_data(dds::DataReader* reader);
  void sweep_loop();
  void emit(const std::optional<RegistryChange>& c);

  Participant& participant_;
  RegistryConfig config_;
  OnChange on_change_;
  mutable std::mutex mutex_;
  RegistryTable table_;
  std::unique_ptr<Listener> listener_;
  dds::DataReader* reader_ = nullptr;
  std::atomic<bool> stop_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::thread sweeper_;
};

}  // namespace centibots
