#include "centibots/services/registry.hpp"

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Registry.h>
#include <centibots_idl/RegistryPubSubTypes.h>

#include "centibots/services/topic_names.hpp"

namespace centibots {

namespace {
msg::RadioLocation to_msg(RadioLocation r) {
  switch (r) {
    case RadioLocation::kRobot: return msg::RADIO_ROBOT;
    case RadioLocation::kCommandCenter: return msg::RADIO_COMMAND_CENTER;
    case RadioLocation::kNone: break;
  }
  return msg::RADIO_NONE;
}
RadioLocation from_msg(msg::RadioLocation r) {
  switch (r) {
    case msg::RADIO_ROBOT: return RadioLocation::kRobot;
    case msg::RADIO_COMMAND_CENTER: return RadioLocation::kCommandCenter;
    default: return RadioLocation::kNone;
  }
}
msg::ServiceAnnouncement to_msg(const ServiceInfo& i) {
  msg::ServiceAnnouncement m;
  m.service_key(i.key());
  m.kind(i.kind);
  m.id(i.id);
  m.name(i.name);
  m.team(i.team);
  m.capabilities(i.capabilities);
  m.radio_location(to_msg(i.radio_location));
  m.radio_id(i.radio_id);
  m.pid(i.pid);
  m.host(i.host);
  m.started_wall_s(i.started_wall_s);
  m.sequence_number(i.sequence_number);
  m.lease_s(i.lease_s);
  return m;
}
ServiceInfo from_msg(const msg::ServiceAnnouncement& m) {
  ServiceInfo i;
  i.kind = m.kind();
  i.id = m.id();
  i.name = m.name();
  i.team = m.team();
  i.capabilities = m.capabilities();
  i.radio_location = from_msg(m.radio_location());
  i.radio_id = m.radio_id();
  i.pid = m.pid();
  i.host = m.host();
  i.started_wall_s = m.started_wall_s();
  i.sequence_number = m.sequence_number();
  i.lease_s = m.lease_s();
  return i;
}
}  // namespace

// ---- announcer ----

/// The second heartbeat after a match: the matched reader may learn of this writer somewhat
/// later than this writer learned of it (each hears of the other from the Discovery Server).
constexpr auto kMatchRepeat = std::chrono::milliseconds(300);

class ServiceAnnouncer::MatchListener final : public dds::DataWriterListener {
 public:
  explicit MatchListener(ServiceAnnouncer& a) : announcer_(a) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& status) override {
    if (status.current_count_change > 0) announcer_.on_reader_matched();
  }

 private:
  ServiceAnnouncer& announcer_;
};

ServiceAnnouncer::ServiceAnnouncer(Participant& participant, ServiceInfo info, RegistryConfig config)
    : participant_(participant), config_(config), info_(std::move(info)) {
  info_.lease_s = config_.lease_s;
  auto* topic = participant_.topic<msg::ServiceAnnouncementPubSubType>(topics::kServiceAnnouncements);
  match_listener_ = std::make_unique<MatchListener>(*this);
  writer_ = participant_.make_writer(topic, "announcement_writer", match_listener_.get());
  {
    std::lock_guard lock(mutex_);
    publish_locked();
  }
  thread_ = std::thread([this] { run(); });
}

ServiceAnnouncer::~ServiceAnnouncer() {
  stop_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (writer_ != nullptr) {
    writer_->set_listener(nullptr);
    std::lock_guard lock(mutex_);
    auto m = to_msg(info_);
    writer_->dispose(&m, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
    participant_.delete_writer(writer_);
    writer_ = nullptr;
  }
}

void ServiceAnnouncer::publish_locked() {
  if (writer_ == nullptr) return;
  ++info_.sequence_number;
  auto m = to_msg(info_);
  writer_->write(&m);
}

void ServiceAnnouncer::on_reader_matched() {
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(wake_mutex_);
    // Matches come in bursts at start-up: one owed pair serves every reader of the burst.
    if (match_publishes_due_.empty()) match_publishes_due_ = {now, now + kMatchRepeat};
  }
  wake_.notify_all();
}

void ServiceAnnouncer::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.heartbeat_period_s));
  auto next_heartbeat = Clock::now() + period;
  while (!stop_) {
    bool periodic = false;
    {
      std::unique_lock lock(wake_mutex_);
      const auto due = [&] {
        return match_publishes_due_.empty() ? next_heartbeat
                                            : std::min(next_heartbeat, match_publishes_due_.front());
      };
      wake_.wait_until(lock, due(), [&] { return stop_.load() || Clock::now() >= due(); });
      if (stop_) break;
      const auto now = Clock::now();
      if (!match_publishes_due_.empty() && now >= match_publishes_due_.front()) {
        match_publishes_due_.erase(match_publishes_due_.begin());
      } else {
        periodic = true;
      }
    }
    if (periodic) {
      const auto now = Clock::now();
      next_heartbeat += period;
      if (next_heartbeat < now) next_heartbeat = now + period;  // after a stall, no burst to catch up
    }
    std::lock_guard lock(mutex_);
    publish_locked();
  }
}

void ServiceAnnouncer::update(const std::function<void(ServiceInfo&)>& change) {
  std::lock_guard lock(mutex_);
  change(info_);
  publish_locked();
}

ServiceInfo ServiceAnnouncer::info() const {
  std::lock_guard lock(mutex_);
  return info_;
}

// ---- registry ----

class ServiceRegistry::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(ServiceRegistry& r) : registry_(r) {}
  void on_data_available(dds::DataReader* reader) override { registry_.on_data(reader); }

 private:
  ServiceRegistry& registry_;
};

double ServiceRegistry::steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ServiceRegistry::ServiceRegistry(Participant& participant, RegistryConfig config, OnChange on_change)
    : participant_(participant), config_(config), on_change_(std::move(on_change)), table_(config) {
  listener_ = std::make_unique<Listener>(*this);
  auto* topic = participant_.topic<msg::ServiceAnnouncementPubSubType>(topics::kServiceAnnouncements);
  reader_ = participant_.make_reader(topic, "announcement_reader", listener_.get());
  sweeper_ = std::thread([this] { sweep_loop(); });
}

ServiceRegistry::~ServiceRegistry() {
  stop_ = true;
  wake_.notify_all();
  if (sweeper_.joinable()) sweeper_.join();
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    participant_.delete_reader(reader_);
  }
}

void ServiceRegistry::emit(const std::optional<RegistryChange>& c) {
  if (c && on_change_) on_change_(*c);
}

void ServiceRegistry::on_data(dds::DataReader* reader) {
  msg::ServiceAnnouncement m;
  dds::SampleInfo info;
  while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    const double now = steady_now_s();
    std::optional<RegistryChange> change;
    if (info.valid_data) {
      std::lock_guard lock(mutex_);
      change = table_.on_announcement(from_msg(m), now);
    } else if (info.instance_state != dds::ALIVE_INSTANCE_STATE) {
      msg::ServiceAnnouncement key_holder;
      if (reader->get_key_value(&key_holder, info.instance_handle) != ReturnCode_t::RETCODE_OK) continue;
      const char* reason = info.instance_state == dds::NOT_ALIVE_DISPOSED_INSTANCE_STATE ? "shut down" : "writer gone";
      std::lock_guard lock(mutex_);
      change = table_.on_gone(key_holder.service_key(), reason, now);
    }
    emit(change);
  }
}

void ServiceRegistry::sweep_loop() {
  const auto period = std::chrono::duration<double>(config_.sweep_period_s);
  while (!stop_) {
    {
      std::unique_lock lock(wake_mutex_);
      wake_.wait_for(lock, period, [this] { return stop_.load(); });
    }
    if (stop_) break;
    std::vector<RegistryChange> left;
    {
      std::lock_guard lock(mutex_);
      left = table_.sweep(steady_now_s());
    }
    for (const auto& c : left) emit(c);
  }
}

std::vector<RegistryEntry> ServiceRegistry::list() const {
  std::lock_guard lock(mutex_);
  return table_.entries();
}
std::size_t ServiceRegistry::size() const {
  std::lock_guard lock(mutex_);
  return table_.size();
}
bool ServiceRegistry::contains(const std::string& key) const {
  std::lock_guard lock(mutex_);
  return table_.contains(key);
}

}  // namespace centibots
