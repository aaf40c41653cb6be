#pragma once
// The radio API (DESIGN.md, "Two planes"): typed send(destination or broadcast, message) and
// typed handlers over the RadioFrame envelope. Transports — relayed by sim_world, direct over
// a real network, or the in-memory bus of the in-process twin — sit behind one interface, so
// the code above never sees the envelope.
//
// A message type M provides:
//   static constexpr std::uint16_t kKind;   // from radio_kinds.hpp, unique
//   static constexpr const char* kName;
//   to_json / from_json (nlohmann), used with MessagePack on the wire.
#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace centibots::radio {

inline constexpr int kBroadcast = -1;

struct Frame {
  int source = 0;
  int destination = kBroadcast;
  std::uint16_t kind = 0;
  std::uint32_t sequence_number = 0;
  double sent_time_s = 0.0;
  std::vector<std::uint8_t> body;
};

/// Moves frames; knows nothing of message types.
class Transport {
 public:
  virtual ~Transport() = default;
  /// This radio's address on the radio plane.
  [[nodiscard]] virtual int address() const = 0;
  /// Hands a frame to the medium; false when the transport refused it (e.g. not connected).
  virtual bool transmit(const Frame& frame) = 0;
  /// Called from the transport's thread for every frame addressed to us or broadcast.
  virtual void set_receiver(std::function<void(const Frame&)> receiver) = 0;
};

/// The receiver a transport hands frames to: set from the radio's thread, called from the
/// transport's thread. Shared by every transport so each does not guard it anew.
class ReceiverSlot {
 public:
  void set(std::function<void(const Frame&)> receiver) {
    std::lock_guard lock(mutex_);
    receiver_ = std::move(receiver);
  }
  /// Calls the receiver (if any) outside the lock, so it may take its own locks.
  void deliver(const Frame& frame) {
    std::function<void(const Frame&)> r;
    {
      std::lock_guard lock(mutex_);
      r = receiver_;
    }
    if (r) r(frame);
  }

 private:
  std::mutex mutex_;
  std::function<void(const Frame&)> receiver_;
};

struct RadioLimits {
  /// Frames with a larger body are refused at send and dropped at receive.
  std::size_t max_body_bytes = 4096;
  /// Token-bucket rate limit on sends, frames per second of the radio's clock.
  double max_frames_per_s = 200.0;
  /// Bucket depth, frames.
  double burst_frames = 50.0;
};

struct RadioStats {
  std::uint64_t sent = 0;
  std::uint64_t refused_oversize = 0;
  std::uint64_t refused_rate = 0;
  std::uint64_t refused_transport = 0;
  std::uint64_t received = 0;
  std::uint64_t dropped_malformed = 0;
  std::uint64_t dropped_unknown_kind = 0;
  /// Frames of a kind passed to Radio::ignore: another component's traffic, not an error.
  std::uint64_t dropped_overheard = 0;
  std::uint64_t dropped_oversize = 0;
  std::uint64_t dropped_own = 0;
  std::uint64_t handler_errors = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_received = 0;
};

enum class SendResult { kSent, kOversize, kRateLimited, kTransportRefused, kEncodeFailed };
const char* to_string(SendResult r);

/// Who sent a received message, and when.
struct Envelope {
  int source = 0;
  int destination = kBroadcast;
  double sent_time_s = 0.0;
};

class Radio {
 public:
  using Clock = std::function<double()>;
  using LogDrop = std::function<void(const std::string&)>;

  Radio(Transport& transport, RadioLimits limits, Clock clock, LogDrop log_drop = {});
  ~Radio();
  Radio(const Radio&) = delete;
  Radio& operator=(const Radio&) = delete;

  [[nodiscard]] int address() const { return transport_.address(); }

  template <class M>
  SendResult send(int destination, const M& message) {
    std::vector<std::uint8_t> body;
    try {
      body = nlohmann::json::to_msgpack(nlohmann::json(message));
    } catch (const nlohmann::json::exception&) {
      return SendResult::kEncodeFailed;
    }
    return send_raw(destination, M::kKind, std::move(body));
  }

  /// Registers the handler of message type M (one per type; a later one replaces it).
  /// Handlers run on the transport's thread; they must not block for long.
  template <class M>
  void on(std::function<void(const Envelope&, const M&)> handler) {
    std::lock_guard lock(mutex_);
    handlers_[M::kKind] = [h = std::move(handler)](const Envelope& env, const nlohmann::json& j) {
      h(env, j.get<M>());
    };
    names_[M::kKind] = M::kName;
  }

  /// Frames of `kind` are traffic this radio overhears on a shared medium but has no use
  /// for (another component's message): they are only counted (dropped_overheard), where a
  /// kind nobody declared is logged as unknown. A handler for the kind, registered before or
  /// after, takes precedence.
  void ignore(std::uint16_t kind);
  /// Sends an already-encoded body (for relays and tests of malformed input).
  SendResult send_raw(int destination, std::uint16_t kind, std::vector<std::uint8_t> body);

  [[nodiscard]] RadioStats stats() const;

 private:
  void receive(const Frame& frame);
  bool take_token();

  using Decoder = std::function<void(const Envelope&, const nlohmann::json&)>;
  Transport& transport_;
  RadioLimits limits_;
  Clock clock_;
  LogDrop log_drop_;
  mutable std::mutex mutex_;
  std::unordered_map<std::uint16_t, Decoder> handlers_;
  std::unordered_map<std::uint16_t, std::string> names_;
  /// Unknown kinds already logged: each is logged once, then only counted (a robot's
  /// broadcasts reach services that do not speak that message, every few seconds).
  std::unordered_set<std::uint16_t> unknown_logged_;
  std::unordered_set<std::uint16_t> ignored_;
  RadioStats stats_;
  std::uint32_t next_sequence_ = 1;
  double tokens_;
  double tokens_at_s_ = 0.0;
  bool tokens_started_ = false;
};

}  // namespace centibots::radio
