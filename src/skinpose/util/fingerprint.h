#pragma once
/// \file fingerprint.h
/// A 64-bit fingerprint (FNV-1a) of bytes: model files and checkpoints carry one of their
/// weights, so a damaged file is an error rather than a silently different model.

#include <cstddef>
#include <cstdint>

namespace skinpose {

/// Equal bytes hash equal; one flipped bit changes the hash. Feed pieces in order.
class Fingerprint {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* in = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
      hash_ ^= in[i];
      hash_ *= 1099511628211ull;
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace skinpose
