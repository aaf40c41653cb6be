#pragma once
// Reproducible randomness: one master seed per run; each component draws its own stream,
// derived from the master seed and a stream name, so that adding a random draw in one
// component does not change every other component's sequence (argos3's rng.h explains why).
#include <cstdint>
#include <random>
#include <string_view>

namespace centibots {

/// SplitMix64 finaliser: a well-mixed 64-bit hash step.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27U)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31U);
}

/// The seed of stream `name` (and optional index, e.g. a robot id) under `master_seed`.
constexpr std::uint64_t derive_seed(std::uint64_t master_seed, std::string_view name,
                                    std::uint64_t index = 0) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the name
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return splitmix64(master_seed ^ splitmix64(h ^ splitmix64(index)));
}

using Rng = std::mt19937_64;

inline Rng make_rng(std::uint64_t master_seed, std::string_view name, std::uint64_t index = 0) {
  return Rng(derive_seed(master_seed, name, index));
}

}  // namespace centibots
