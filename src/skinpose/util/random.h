#pragma once
/// \file random.h
/// A random generator whose streams are identical on every platform and thread count:
/// std::uniform_real_distribution and friends are implementation-defined, so skinpose draws
/// its numbers from its own small, fully specified functions.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace skinpose {

/// SplitMix64 finaliser: decorrelates seeds such as (seed, index) pairs.
inline std::uint64_t mix_seed(std::uint64_t value) {
  value += 0x9e3779b97f4a7c15ull;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ull;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebull;
  return value ^ (value >> 31);
}

/// The seed of item `index` of a stream seeded with `seed`: items are independent of each
/// other and of the order or thread in which they are generated.
inline std::uint64_t item_seed(std::uint64_t seed, std::uint64_t index) { return mix_seed(mix_seed(seed) ^ index); }

/// xoshiro256** (Blackman & Vigna): fast, 256-bit state, fully specified output.
class Random {
 public:
  explicit Random(std::uint64_t seed) {
    for (auto& word : state_) {
      seed = mix_seed(seed);
      word = seed;
    }
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotate(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotate(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  /// Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Uniform integer in [0, count).
  std::uint64_t below(std::uint64_t count) { return static_cast<std::uint64_t>(uniform() * static_cast<double>(count)); }
  bool chance(double probability) { return uniform() < probability; }
  /// Standard normal (Box–Muller; one of the pair is discarded to keep the stream simple).
  double normal() {
    const double u = 1.0 - uniform();  // (0, 1]: log is finite
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * uniform());
  }

 private:
  static std::uint64_t rotate(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace skinpose
