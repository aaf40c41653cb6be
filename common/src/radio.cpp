#include "centibots/common/radio.hpp"

#include <algorithm>

namespace centibots::radio {

const char* to_string(SendResult r) {
  switch (r) {
    case SendResult::kSent: return "sent";
    case SendResult::kOversize: return "oversize";
    case SendResult::kRateLimited: return "rate-limited";
    case SendResult::kTransportRefused: return "transport-refused";
    case SendResult::kEncodeFailed: return "encode-failed";
  }
  return "?";
}

Radio::Radio(Transport& transport, RadioLimits limits, Clock clock, LogDrop log_drop)
    : transport_(transport), limits_(limits), clock_(std::move(clock)),
      log_drop_(std::move(log_drop)), tokens_(limits.burst_frames) {
  transport_.set_receiver([this](const Frame& f) { receive(f); });
}

Radio::~Radio() { transport_.set_receiver({}); }

bool Radio::take_token() {
  const double now = clock_();
  if (!tokens_started_) {
    tokens_started_ = true;
    tokens_at_s_ = now;
  }
  tokens_ = std::min(limits_.burst_frames,
                     tokens_ + std::max(0.0, now - tokens_at_s_) * limits_.max_frames_per_s);
  tokens_at_s_ = std::max(tokens_at_s_, now);
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

SendResult Radio::send_raw(int destination, std::uint16_t kind, std::vector<std::uint8_t> body) {
  Frame frame;
  {
    std::lock_guard lock(mutex_);
    if (body.size() > limits_.max_body_bytes) {
      ++stats_.refused_oversize;
      return SendResult::kOversize;
    }
    if (!take_token()) {
      ++stats_.refused_rate;
      return SendResult::kRateLimited;
    }
    frame.source = transport_.address();
    frame.destination = destination;
    frame.kind = kind;
    frame.sequence_number = next_sequence_++;
    frame.sent_time_s = clock_();
    frame.body = std::move(body);
  }
  if (!transport_.transmit(frame)) {
    std::lock_guard lock(mutex_);
    ++stats_.refused_transport;
    return SendResult::kTransportRefused;
  }
  std::lock_guard lock(mutex_);
  ++stats_.sent;
  stats_.bytes_sent += frame.body.size();
  return SendResult::kSent;
}

void Radio::receive(const Frame& frame) {
  Decoder decoder;
  std::string name;
  {
    std::lock_guard lock(mutex_);
    if (frame.source == transport_.address()) {
      ++stats_.dropped_own;  // our own broadcast echoed by the medium
      return;
    }
    if (frame.body.size() > limits_.max_body_bytes) {
      ++stats_.dropped_oversize;
      if (log_drop_) {
        log_drop_("radio: dropped oversize frame (" + std::to_string(frame.body.size()) +
                  " bytes) from " + std::to_string(frame.source));
      }
      return;
    }
    const auto it = handlers_.find(frame.kind);
    if (it == handlers_.end()) {
      if (ignored_.contains(frame.kind)) {
        ++stats_.dropped_overheard;
        return;
      }
      ++stats_.dropped_unknown_kind;
      if (log_drop_ && unknown_logged_.insert(frame.kind).second) {
        log_drop_("radio: dropped frame of unknown kind " + std::to_string(frame.kind) + " from " +
                  std::to_string(frame.source) + " (further ones of this kind are counted, not logged)");
      }
      return;
    }
    decoder = it->second;
    name = names_[frame.kind];
    ++stats_.received;
    stats_.bytes_received += frame.body.size();
  }
  try {
    const auto j = nlohmann::json::from_msgpack(frame.body);
    decoder(Envelope{frame.source, frame.destination, frame.sent_time_s}, j);
  } catch (const nlohmann::json::exception& e) {
    std::lock_guard lock(mutex_);
    --stats_.received;
    ++stats_.dropped_malformed;
    if (log_drop_) {
      log_drop_("radio: dropped malformed " + name + " frame from " +
                std::to_string(frame.source) + ": " + e.what());
    }
  } catch (const std::exception& e) {
    // A handler bug must not take the transport thread down with it.
    std::lock_guard lock(mutex_);
    ++stats_.handler_errors;
    if (log_drop_) log_drop_("radio: handler of " + name + " failed: " + e.what());
  }
}

void Radio::ignore(std::uint16_t kind) {
  std::lock_guard lock(mutex_);
  ignored_.insert(kind);
}

RadioStats Radio::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace centibots::radio
