#include "centibots/dispatch/dispatcher_chooser.hpp"

#include <algorithm>

namespace centibots::dispatch {

DispatcherChooser::DispatcherChooser(std::vector<DispatcherId> known, DispatcherId preferred,
                                     ChooserConfig config)
    : preferred_(preferred), config_(config) {
  order_.push_back(preferred);
  for (DispatcherId d : known) {
    if (std::find(order_.begin(), order_.end(), d) == order_.end()) order_.push_back(d);
  }
}

bool DispatcherChooser::available(DispatcherId d, double now_s) const {
  auto it = marks_.find(d);
  if (it == marks_.end()) return true;
  return !it->second.dead && now_s >= it->second.retry_at_s;
}

std::vector<DispatcherId> DispatcherChooser::candidates(double now_s) const {
  std::vector<DispatcherId> out;
  for (DispatcherId d : order_) {
    if (available(d, now_s)) out.push_back(d);
  }
  return out;
}

std::optional<DispatcherId> DispatcherChooser::ask_next(double now_s) {
  for (DispatcherId d : order_) {
    if (!available(d, now_s)) continue;
    if (std::find(tried_.begin(), tried_.end(), d) != tried_.end()) continue;
    tried_.push_back(d);
    pending_ = d;
    pending_since_s_ = now_s;
    return d;
  }
  pending_.reset();
  return std::nullopt;
}

std::optional<DispatcherId> DispatcherChooser::begin_request(double now_s) {
  tried_.clear();
  return ask_next(now_s);
}

void DispatcherChooser::on_job(DispatcherId from, [[maybe_unused]] double now_s) {
  marks_.erase(from);
  current_ = from;
  if (pending_ == from) pending_.reset();
  tried_.clear();
}

std::optional<DispatcherId> DispatcherChooser::on_no_jobs(DispatcherId from, double now_s) {
  // Load balancing (paper 4.2): an empty dispatcher is skipped for a while, as the robot
  // moves on to one that still has work; it may receive a hand-over later.
  Mark& m = marks_[from];
  m.retry_at_s = now_s + config_.retry_empty_after_s;
  if (pending_ != from) return std::nullopt;  // a stale answer; the pending request stands
  return ask_next(now_s);
}

std::optional<DispatcherId> DispatcherChooser::poll(double now_s) {
  if (!pending_ || now_s - pending_since_s_ < config_.answer_timeout_s) return std::nullopt;
  Mark& m = marks_[*pending_];
  m.retry_at_s = now_s + config_.retry_unreachable_after_s;
  return ask_next(now_s);
}

std::optional<DispatcherId> DispatcherChooser::mark_dead(DispatcherId d, double now_s) {
  marks_[d].dead = true;
  if (current_ == d) current_.reset();
  if (pending_ != d) return std::nullopt;
  return ask_next(now_s);
}

void DispatcherChooser::mark_alive(DispatcherId d) { marks_.erase(d); }

}  // namespace centibots::dispatch
