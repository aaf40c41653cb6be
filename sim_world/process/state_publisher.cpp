#include "state_publisher.hpp"

namespace centibots {

StatePublisher::StatePublisher(BodyServer& bodies) : bodies_(bodies), thread_([this] { run(); }) {}

StatePublisher::~StatePublisher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void StatePublisher::post(const world::RobotState& state, double stamp_s, std::uint32_t last_command_sequence) {
  {
    std::lock_guard lock(mutex_);
    auto [it, fresh] = pending_.insert_or_assign(state.id, Pending{state, stamp_s, last_command_sequence});
    if (!fresh) ++coalesced_;
  }
  cv_.notify_one();
}

std::uint64_t StatePublisher::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

std::uint64_t StatePublisher::coalesced() const {
  std::lock_guard lock(mutex_);
  return coalesced_;
}

void StatePublisher::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    cv_.wait(lock, [&] { return stop_ || !pending_.empty(); });
    if (stop_) return;  // states not yet written do not matter once the world stops
    std::map<world::RobotId, Pending> batch;
    batch.swap(pending_);
    lock.unlock();
    for (const auto& [id, p] : batch) bodies_.publish_state(p.state, p.stamp_s, p.last_command_sequence);
    lock.lock();
    written_ += batch.size();
  }
}

}  // namespace centibots
