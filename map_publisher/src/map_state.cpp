// Persistence of the fusion state (issue 6: "restarting it loses nothing it had received").
// Binary layout, little-endian as the host writes it (the state never leaves the machine):
//   magic "CBLOGODD" | u32 version | i32 width | i32 height | f64 resolution | f64 origin x, y
//   | u64 id count | (u32 robot, u32 sequence) * count | f32 log-odds * width * height
//   | u64 FNV-1a checksum of everything before it.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "centibots/mapping/log_odds_map.hpp"

namespace centibots::mapping {
namespace {

constexpr char kMagic[8] = {'C', 'B', 'L', 'O', 'G', 'O', 'D', 'D'};
// Version 2 appends the stood-on mask (one byte a cell); version 1 states load without it.
constexpr std::uint32_t kVersion = 2;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 1099511628211ULL;
  }
  return h;
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

/// Reads sequentially from a buffer; every read checks the remaining length.
class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  template <class T>
  bool get(T& v) {
    if (s_.size() - pos_ < sizeof(T)) return false;
    std::memcpy(&v, s_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  [[nodiscard]] std::size_t remaining() const { return s_.size() - pos_; }

 private:
  const std::string& s_;
  std::size_t pos_ = 0;
};

MappingError corrupt(const std::string& path, const std::string& what) {
  return {MappingError::Kind::kCorruptState, path, "corrupt map state: " + what};
}

}  // namespace

Expected<bool, MappingError> LogOddsMap::save_state(const std::string& path) const {
  std::string out;
  out.reserve(64 + fused_.size() * 8 + cells_.size() * 4);
  out.append(kMagic, sizeof(kMagic));
  put(out, kVersion);
  put(out, static_cast<std::int32_t>(geometry_.width()));
  put(out, static_cast<std::int32_t>(geometry_.height()));
  put(out, geometry_.resolution_m());
  put(out, geometry_.origin_m().x());
  put(out, geometry_.origin_m().y());
  put(out, static_cast<std::uint64_t>(fused_.size()));
  for (const ScanId& id : fused_) {
    put(out, id.robot);
    put(out, id.sequence);
  }
  out.append(reinterpret_cast<const char*>(cells_.data()), cells_.size() * sizeof(float));
  out.append(reinterpret_cast<const char*>(stood_on_.data()), stood_on_.size());
  put(out, fnv1a(out));
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return unexpected(MappingError{MappingError::Kind::kIoFailed, tmp, "cannot open for writing"});
    f.write(out.data(), static_cast<std::streamsize>(out.size()));
    if (!f) return unexpected(MappingError{MappingError::Kind::kIoFailed, tmp, "write failed"});
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return unexpected(MappingError{MappingError::Kind::kIoFailed, path, "rename from .tmp failed"});
  }
  return true;
}

Expected<bool, MappingError> LogOddsMap::load_state(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return unexpected(MappingError{MappingError::Kind::kIoFailed, path, "cannot open for reading"});
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof(kMagic) + sizeof(std::uint64_t)) return unexpected(corrupt(path, "file too short"));
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) return unexpected(corrupt(path, "bad magic"));
  const std::string body = bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body.size(), sizeof(stored));
  if (stored != fnv1a(body)) return unexpected(corrupt(path, "checksum mismatch (truncated or damaged)"));
  Reader r(body);
  char magic[8];
  std::uint32_t version = 0;
  std::int32_t width = 0, height = 0;
  double res = 0, ox = 0, oy = 0;
  std::uint64_t count = 0;
  if (!r.get(magic) || !r.get(version) || !r.get(width) || !r.get(height) || !r.get(res) ||
      !r.get(ox) || !r.get(oy) || !r.get(count)) {
    return unexpected(corrupt(path, "header truncated"));
  }
  if (version != 1 && version != kVersion) {
    return unexpected(corrupt(path, "unsupported version " + std::to_string(version)));
  }
  if (width != geometry_.width() || height != geometry_.height() ||
      std::abs(res - geometry_.resolution_m()) > 1e-9 ||
      std::abs(ox - geometry_.origin_m().x()) > 1e-9 || std::abs(oy - geometry_.origin_m().y()) > 1e-9) {
    return unexpected(MappingError{MappingError::Kind::kGridMismatch, path,
                                   "state grid " + std::to_string(width) + "x" + std::to_string(height) +
                                       " does not match the configured map grid"});
  }
  const std::size_t cell_bytes = cells_.size() * sizeof(float) + (version >= 2 ? stood_on_.size() : 0);
  if (count > r.remaining() / 8 || r.remaining() != count * 8 + cell_bytes) {
    return unexpected(corrupt(path, "size does not match its header"));
  }
  std::set<ScanId> ids;
  for (std::uint64_t i = 0; i < count; ++i) {
    ScanId id;
    r.get(id.robot);
    r.get(id.sequence);
    ids.insert(id);
  }
  std::vector<float> cells(cells_.size());
  for (float& c : cells) {
    r.get(c);
    if (!std::isfinite(c)) return unexpected(corrupt(path, "non-finite log-odds"));
  }
  std::vector<std::uint8_t> stood(stood_on_.size(), 0);
  if (version >= 2) {
    for (auto& b : stood) {
      r.get(b);
      if (b > 1) return unexpected(corrupt(path, "stood-on mask value " + std::to_string(b)));
    }
  }
  cells_ = std::move(cells);
  stood_on_ = std::move(stood);
  fused_ = std::move(ids);
  return true;
}

}  // namespace centibots::mapping
