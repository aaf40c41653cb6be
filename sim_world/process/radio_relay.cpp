#include "radio_relay.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <centibots_idl/Body.h>
#include <centibots_idl/BodyPubSubTypes.h>
#include <centibots_idl/Radio.h>
#include <centibots_idl/RadioPubSubTypes.h>

#include <cstring>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/radio_frame_convert.hpp"
#include "centibots/services/topic_names.hpp"

namespace centibots {

namespace {
constexpr std::size_t kHeaderBytes = 4 + 4 + 2 + 4 + 8;

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}
template <class T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}
}  // namespace

std::vector<std::uint8_t> pack_envelope(const radio::Frame& f) {
  std::vector<std::uint8_t> out;
  out.reserve(kHeaderBytes + f.body.size());
  put<std::int32_t>(out, f.source);
  put<std::int32_t>(out, f.destination);
  put<std::uint16_t>(out, f.kind);
  put<std::uint32_t>(out, f.sequence_number);
  put<double>(out, f.sent_time_s);
  out.insert(out.end(), f.body.begin(), f.body.end());
  return out;
}

bool unpack_envelope(const std::vector<std::uint8_t>& payload, radio::Frame& out) {
  if (payload.size() < kHeaderBytes) return false;
  const auto* p = payload.data();
  out.source = get<std::int32_t>(p);
  out.destination = get<std::int32_t>(p + 4);
  out.kind = get<std::uint16_t>(p + 8);
  out.sequence_number = get<std::uint32_t>(p + 10);
  out.sent_time_s = get<double>(p + 14);
  out.body.assign(payload.begin() + kHeaderBytes, payload.end());
  return true;
}

class RadioRelay::Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(RadioRelay& r) : r_(r) {}
  void on_data_available(dds::DataReader* reader) override { r_.on_data(reader); }

 private:
  RadioRelay& r_;
};

struct RadioRelay::Outgoing {
  msg::RadioDelivery m;
};

RadioRelay::RadioRelay(Participant& participant, world::NodeId base_station_node)
    : participant_(participant),
      base_node_(base_station_node),
      downlink_(participant, topics::kRadioDownlink, "radio_writer") {
  listener_ = std::make_unique<Listener>(*this);
  uplink_ = participant_.make_reader(participant_.topic<msg::RadioFramePubSubType>(topics::kRadioUplink),
                                     "radio_uplink_reader", listener_.get(), 1);
  // The base services that are always there; dispatchers' writers come with their first frame.
  for (int address : {radio::kAllBaseServices, radio::kCommanderAddress, radio::kMapPublisherAddress,
                      radio::kSpareAddress}) {
    downlink_.open(address);
  }
  writer_thread_ = std::thread([this] { write_loop(); });
}

void RadioRelay::write_loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    outgoing_cv_.wait(lock, [&] { return stop_ || !outgoing_.empty(); });
    if (stop_) return;
    std::deque<std::unique_ptr<Outgoing>> batch;
    batch.swap(outgoing_);
    lock.unlock();
    for (auto& o : batch) downlink_.write(o->m.receiver(), &o->m);
    lock.lock();
    stats_.frames_out += batch.size();
  }
}

RadioRelay::~RadioRelay() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  outgoing_cv_.notify_all();
  if (writer_thread_.joinable()) writer_thread_.join();
  if (uplink_ != nullptr) {
    uplink_->set_listener(nullptr);
    participant_.delete_reader(uplink_);
  }
  // downlink_'s writers go with it, after the writer thread: nobody writes any more.
}

void RadioRelay::on_data(dds::DataReader* uplink) {
  msg::RadioFrame m;
  dds::SampleInfo info;
  while (uplink->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    auto f = from_dds_frame(m);
    std::lock_guard lock(mutex_);
    if (!f) {
      ++stats_.malformed;
      continue;
    }
    queue_.push_back(std::move(*f));
  }
}

void RadioRelay::push_uplink(world::World& world) {
  std::vector<radio::Frame> frames;
  {
    std::lock_guard lock(mutex_);
    frames.swap(queue_);
    stats_.frames_in += frames.size();
  }
  auto node_of = [&](int address) -> world::NodeId {
    return radio::is_base_station(address) ? base_node_ : static_cast<world::NodeId>(address);
  };
  std::uint64_t refused = 0;
  for (const auto& f : frames) {
    world::RadioFrame wf;
    wf.source = node_of(f.source);
    if (f.destination == radio::kAllBaseServices) wf.destination = base_node_;
    else if (!radio::is_broadcast(f.destination)) wf.destination = node_of(f.destination);
    if (f.destination == radio::kNeighbours) wf.max_hops = 1;
    wf.kind = f.kind;
    wf.payload = pack_envelope(f);
    if (wf.destination && *wf.destination == wf.source) {
      continue;  // between two services behind the same base station: not a radio matter
    }
    const auto outcome = world.send(wf);
    refused += outcome.dropped.has_value();
  }
  std::lock_guard lock(mutex_);
  stats_.refused_by_medium += refused;
}

void RadioRelay::deliver(world::World& world) {
  const auto delivered = world.take_delivered();
  std::vector<std::unique_ptr<Outgoing>> out;
  for (const auto& d : delivered) {
    radio::Frame f;
    if (!unpack_envelope(d.frame->payload, f)) continue;
    int receiver = static_cast<int>(d.receiver);
    if (d.receiver == base_node_) {
      const bool every_service = radio::is_broadcast(f.destination) || f.destination == radio::kAllBaseServices;
      receiver = every_service ? radio::kAllBaseServices : f.destination;
    }
    if (receiver == f.source) continue;
    auto o = std::make_unique<Outgoing>();
    msg::RadioDelivery& m = o->m;
    m.receiver(receiver);
    m.delivery_time_s(d.delivery_time_s);
    m.hops(d.hops);
    m.source(f.source);
    m.destination(f.destination);
    m.kind(f.kind);
    m.sequence_number(f.sequence_number);
    m.sent_time_s(f.sent_time_s);
    m.body(std::move(f.body));
    out.push_back(std::move(o));
  }
  if (out.empty()) return;
  {
    std::lock_guard lock(mutex_);
    for (auto& o : out) outgoing_.push_back(std::move(o));
    while (outgoing_.size() > kMaxQueued) {
      outgoing_.pop_front();
      ++stats_.dropped_overload;
    }
  }
  outgoing_cv_.notify_one();
}

RelayStats RadioRelay::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace centibots
