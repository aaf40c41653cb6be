#include "centibots/twin/world_radio.hpp"

#include <cstring>

#include "centibots/common/radio_addresses.hpp"

namespace centibots::twin {

class WorldRadioHub::Endpoint final : public radio::Transport {
 public:
  Endpoint(WorldRadioHub& hub, int address) : hub_(hub), address_(address) {}
  ~Endpoint() override { hub_.endpoints_.erase(address_); }
  [[nodiscard]] int address() const override { return address_; }
  bool transmit(const radio::Frame& frame) override { return hub_.transmit(frame); }
  void set_receiver(std::function<void(const radio::Frame&)> r) override { receiver_ = std::move(r); }
  std::function<void(const radio::Frame&)> receiver_;

 private:
  WorldRadioHub& hub_;
  int address_;
};

namespace {
struct Header {
  std::int32_t source;
  std::int32_t destination;
  std::uint32_t sequence;
  double sent_time_s;
};
}  // namespace

std::unique_ptr<radio::Transport> WorldRadioHub::attach(int address) {
  auto e = std::make_unique<Endpoint>(*this, address);
  endpoints_[address] = e.get();
  return e;
}

void WorldRadioHub::deliver(int address, const radio::Frame& frame) {
  const auto it = endpoints_.find(address);
  if (it == endpoints_.end() || !it->second->receiver_ || address == frame.source) return;
  ++delivered_;
  it->second->receiver_(frame);
}

bool WorldRadioHub::transmit(const radio::Frame& frame) {
  const bool from_base = radio::is_base_station(frame.source);
  const bool to_base = frame.destination == radio::kAllBaseServices ||
                       (frame.destination >= 0 && radio::is_base_station(frame.destination));
  if (from_base && to_base) {  // same computer at the command center: no radio hop
    if (frame.destination == radio::kAllBaseServices) {
      for (auto& [a, e] : std::map<int, Endpoint*>(endpoints_))
        if (radio::is_base_station(a)) deliver(a, frame);
    } else {
      deliver(frame.destination, frame);
    }
    return true;
  }
  world::RadioFrame out;
  out.source = from_base ? base_node_ : static_cast<world::NodeId>(frame.source);
  if (to_base) out.destination = base_node_;
  else if (frame.destination >= 0) out.destination = static_cast<world::NodeId>(frame.destination);
  if (frame.destination == radio::kNeighbours) out.max_hops = 1;
  out.kind = frame.kind;
  const Header h{frame.source, frame.destination, frame.sequence_number, frame.sent_time_s};
  out.payload.resize(sizeof(Header) + frame.body.size());
  std::memcpy(out.payload.data(), &h, sizeof(Header));
  if (!frame.body.empty()) std::memcpy(out.payload.data() + sizeof(Header), frame.body.data(), frame.body.size());
  return !world_.send(out).dropped.has_value();
}

void WorldRadioHub::pump() {
  for (const auto& d : world_.take_delivered()) {
    const auto& p = d.frame->payload;
    if (p.size() < sizeof(Header)) continue;
    Header h{};
    std::memcpy(&h, p.data(), sizeof(Header));
    radio::Frame f;
    f.source = h.source;
    f.destination = h.destination;
    f.kind = d.frame->kind;
    f.sequence_number = h.sequence;
    f.sent_time_s = h.sent_time_s;
    f.body.assign(p.begin() + static_cast<std::ptrdiff_t>(sizeof(Header)), p.end());
    if (d.receiver == base_node_) {
      if (h.destination == radio::kAllBaseServices || radio::is_broadcast(h.destination)) {
        for (auto& [a, e] : std::map<int, Endpoint*>(endpoints_))
          if (radio::is_base_station(a)) deliver(a, f);
      } else {
        deliver(h.destination, f);
      }
    } else {
      deliver(static_cast<int>(d.receiver), f);
    }
  }
}

}  // namespace centibots::twin
