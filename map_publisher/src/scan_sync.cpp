#include "centibots/mapping/scan_sync.hpp"

#include <algorithm>

namespace centibots::mapping {

bool ScanStore::add(const ScanMessage& scan) {
  auto& of_robot = scans_[scan.robot];
  if (!of_robot.emplace(scan.sequence, scan).second) return false;
  ++size_;
  auto& p = prefix_[scan.robot];
  while (of_robot.count(p) != 0) ++p;
  return true;
}

bool ScanStore::has(ScanId id) const {
  const auto it = scans_.find(id.robot);
  return it != scans_.end() && it->second.count(id.sequence) != 0;
}

std::uint32_t ScanStore::prefix(std::uint32_t robot) const {
  const auto it = prefix_.find(robot);
  return it == prefix_.end() ? 0 : it->second;
}

ScanDigest ScanStore::digest(std::size_t max_runs) const {
  ScanDigest d;
  std::size_t runs = 0;
  for (const auto& [robot, n] : prefix_) {
    d.robots.push_back(robot);
    d.have.push_back(n);
    const auto& of_robot = scans_.at(robot);
    // Runs of consecutive sequences past the prefix (the one at `n` is missing by definition).
    for (auto it = of_robot.upper_bound(n); it != of_robot.end() && runs < max_runs; ++runs) {
      const std::uint32_t first = it->first;
      std::uint32_t end = first + 1;
      for (++it; it != of_robot.end() && it->first == end; ++it) ++end;
      d.beyond.insert(d.beyond.end(), {robot, first, end});
    }
  }
  return d;
}

std::vector<ScanMessage> ScanStore::missing(const ScanDigest& peer, std::size_t max_count,
                                            std::optional<std::uint32_t> skip_robot) const {
  std::map<std::uint32_t, std::uint32_t> peer_has;
  for (std::size_t i = 0; i < peer.robots.size() && i < peer.have.size(); ++i) peer_has[peer.robots[i]] = peer.have[i];
  // robot -> (first -> end) of the runs the peer holds past its prefix
  std::map<std::uint32_t, std::map<std::uint32_t, std::uint32_t>> peer_runs;
  for (std::size_t i = 0; i + 2 < peer.beyond.size(); i += 3) {
    if (peer.beyond[i + 2] > peer.beyond[i + 1]) peer_runs[peer.beyond[i]][peer.beyond[i + 1]] = peer.beyond[i + 2];
  }
  auto peer_holds = [&](std::uint32_t robot, std::uint32_t seq) {
    const auto r = peer_runs.find(robot);
    if (r == peer_runs.end()) return false;
    auto it = r->second.upper_bound(seq);
    if (it == r->second.begin()) return false;
    --it;
    return seq >= it->first && seq < it->second;
  };
  // One cursor per robot, each at the peer's prefix; then round-robin.
  using Cursor = std::map<std::uint32_t, ScanMessage>::const_iterator;
  std::vector<std::pair<Cursor, Cursor>> cursors;
  for (const auto& [robot, of_robot] : scans_) {
    if (skip_robot && robot == *skip_robot) continue;
    const auto it = peer_has.find(robot);
    const std::uint32_t from = it == peer_has.end() ? 0 : it->second;
    auto begin = of_robot.lower_bound(from);
    if (begin != of_robot.end()) cursors.emplace_back(begin, of_robot.end());
  }
  std::vector<ScanMessage> out;
  while (out.size() < max_count && !cursors.empty()) {
    for (auto c = cursors.begin(); c != cursors.end() && out.size() < max_count;) {
      // The next scan of this robot the peer lacks, if any.
      while (c->first != c->second && peer_holds(c->first->second.robot, c->first->first)) ++c->first;
      if (c->first == c->second) {
        c = cursors.erase(c);
        continue;
      }
      out.push_back(c->first->second);
      if (++c->first == c->second) c = cursors.erase(c);
      else ++c;
    }
  }
  return out;
}

std::vector<ScanBatch> pack_batches(std::vector<ScanMessage> scans, std::size_t max_body_bytes) {
  // The batch's own framing: a one-key map and the array header (a few bytes); kept apart.
  constexpr std::size_t kFramingBytes = 16;
  std::vector<ScanBatch> out;
  ScanBatch current;
  std::size_t bytes = kFramingBytes;
  for (ScanMessage& s : scans) {
    const std::size_t n = nlohmann::json::to_msgpack(nlohmann::json(s)).size();
    if (n + kFramingBytes > max_body_bytes) continue;
    if (bytes + n > max_body_bytes) {
      out.push_back(std::move(current));
      current = ScanBatch{};
      bytes = kFramingBytes;
    }
    bytes += n;
    current.scans.push_back(std::move(s));
  }
  if (!current.scans.empty()) out.push_back(std::move(current));
  return out;
}

}  // namespace centibots::mapping
