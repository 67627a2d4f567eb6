#pragma once
/// @file
/// Seeds: one top-level seed derives the seed of every randomised stage, so that the same seed
/// gives the same plan. Each randomised part owns a std::mt19937_64 seeded from its options.

#include <cstdint>
#include <string_view>

namespace manitour {

/// SplitMix64's finaliser: a bijection of 64-bit words that spreads every input bit over the
/// output.
constexpr uint64_t Mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// A well-mixed 64-bit seed for the stage named `stage` (e.g. "isodata", "ik") from `seed`.
/// SplitMix64 over the seed combined with an FNV-1a hash of the name.
constexpr uint64_t DeriveSeed(uint64_t seed, std::string_view stage) {
  uint64_t h = 1469598103934665603ull;
  for (char c : stage) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return Mix64(seed + 0x9e3779b97f4a7c15ull * (h | 1));
}

/// A seed for item `index` of a parallel batch: results do not depend on the thread count.
constexpr uint64_t DeriveSeed(uint64_t seed, uint64_t index) {
  return Mix64(seed + 0x9e3779b97f4a7c15ull * (index + 1));
}

}  // namespace manitour
