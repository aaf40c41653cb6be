#pragma once
// Scan sharing by anti-entropy (issue 6): every mapper, and the map_publisher, keeps every
// scan it holds (its own and the others') in a ScanStore and tells the nodes it knows what
// it has with a small ScanDigest; a node that hears a digest answers with the scans the
// sender lacks, in ScanBatch frames. Whenever any radio route exists between two nodes
// (directly, or multi-hop through other robots) their stores converge, so
// - a mapper plans on what the whole team has seen, not only on what it saw itself (planning
//   on the own scans alone, each mapper explored the whole building on its own);
// - a relay lost while a mapper was out of range is made up when it comes back (the digest
//   asks again), where a fire-and-forget relay was lost for good;
// - a mapper carries the others' scans to the base (and to the other mappers) as it moves.
// The Centibots mappers shared their maps over the same ad-hoc mesh (paper, section 2).
// Sans-IO: the caller sends the digests and batches it is given.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "centibots/common/radio_kinds.hpp"
#include "centibots/mapping/scan_message.hpp"

namespace centibots::mapping {

/// "I hold scans 0..have[i]-1 of robots[i], and beyond that the runs in `beyond`" (flat
/// triples robot, first, end: sequences first..end-1 held). Without the runs beyond the
/// prefix, one lost scan made every peer send again everything after it, at every digest:
/// in a test run the four mappers home together drowned the channel that way and their own
/// uploads stalled. `final`: sent by the map_publisher once mapping is over for the team.
struct ScanDigest {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingScanDigest;
  static constexpr const char* kName = "MappingScanDigest";
  std::vector<std::uint32_t> robots;
  std::vector<std::uint32_t> have;
  std::vector<std::uint32_t> beyond;
  bool final = false;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(ScanDigest, robots, have, beyond, final)
};

/// Scans the receiver's digest said it lacks (of any robots).
struct ScanBatch {
  static constexpr std::uint16_t kKind = radio::kinds::kMappingScanBatch;
  static constexpr const char* kName = "MappingScanBatch";
  std::vector<ScanMessage> scans;
  NLOHMANN_DEFINE_TYPE_INTRUSIVE(ScanBatch, scans)
};

class ScanStore {
 public:
  /// Keeps the scan; false when it was held already.
  bool add(const ScanMessage& scan);
  [[nodiscard]] bool has(ScanId id) const;
  /// Length of the run of sequences 0..n-1 held for `robot`.
  [[nodiscard]] std::uint32_t prefix(std::uint32_t robot) const;
  /// At most `max_runs` runs beyond the prefixes are listed (a peer may resend what lies
  /// past them: harmless, the store keeps one copy).
  [[nodiscard]] ScanDigest digest(std::size_t max_runs = 64) const;
  /// Up to `max_count` scans held here that the sender of `peer` lacks (beyond its prefix
  /// of each robot and not in its runs), oldest first, taken in turn from each robot so that one long backlog
  /// does not starve the others. Scans of `skip_robot` are left out (they travel another way).
  [[nodiscard]] std::vector<ScanMessage> missing(const ScanDigest& peer, std::size_t max_count,
                                                 std::optional<std::uint32_t> skip_robot = {}) const;
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  std::map<std::uint32_t, std::map<std::uint32_t, ScanMessage>> scans_;
  std::map<std::uint32_t, std::uint32_t> prefix_;
  std::size_t size_ = 0;
};

/// Splits scans into batches whose encoded body (MessagePack, as the radio sends it) stays
/// within `max_body_bytes`; a scan too big on its own is dropped (none is: ~0.6 kB each).
std::vector<ScanBatch> pack_batches(std::vector<ScanMessage> scans, std::size_t max_body_bytes);

}  // namespace centibots::mapping
