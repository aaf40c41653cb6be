#pragma once
// An in-memory radio medium: every attached transport reaches every other one, at once.
// For tests of code above the radio API and for the in-process twin before a world model
// is attached (the twin's real medium is the world's range-limited radio).
#include <functional>
#include <map>
#include <memory>
#include <mutex>

#include "centibots/common/radio.hpp"
#include "centibots/common/radio_addresses.hpp"

namespace centibots::radio {

class InMemoryBus {
 public:
  class Endpoint final : public Transport {
   public:
    Endpoint(InMemoryBus& bus, int address) : bus_(bus), address_(address) {}
    ~Endpoint() override { bus_.detach(address_); }
    [[nodiscard]] int address() const override { return address_; }
    bool transmit(const Frame& frame) override { return bus_.deliver(frame); }
    void set_receiver(std::function<void(const Frame&)> receiver) override {
      std::lock_guard lock(bus_.mutex_);
      receiver_ = std::move(receiver);
    }

   private:
    friend class InMemoryBus;
    InMemoryBus& bus_;
    int address_;
    std::function<void(const Frame&)> receiver_;
  };

  /// A transport at `address`; it detaches itself when destroyed.
  std::unique_ptr<Endpoint> attach(int address) {
    auto e = std::make_unique<Endpoint>(*this, address);
    std::lock_guard lock(mutex_);
    endpoints_[address] = e.get();
    return e;
  }

 private:
  void detach(int address) {
    std::lock_guard lock(mutex_);
    endpoints_.erase(address);
  }
  bool deliver(const Frame& frame) {
    std::vector<std::function<void(const Frame&)>> targets;
    {
      std::lock_guard lock(mutex_);
      for (auto& [addr, e] : endpoints_) {
        if (addr == frame.source || !e->receiver_) continue;
        if (is_broadcast(frame.destination) || frame.destination == addr) targets.push_back(e->receiver_);
      }
    }
    for (auto& t : targets) t(frame);
    return true;
  }

  std::mutex mutex_;
  std::map<int, Endpoint*> endpoints_;
};

}  // namespace centibots::radio
