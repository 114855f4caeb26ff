// FNV-1a over raw bytes: the determinism hashes (HashPoses, HashBodies).
// Private to engine/src.
#pragma once

#include <cstddef>
#include <cstdint>

namespace reach::engine_detail {

class Fnv1a {
 public:
  void Mix(const void* data, size_t size) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      hash_ ^= p[i];
      hash_ *= 1099511628211ull;
    }
  }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 1469598103934665603ull;
};

}  // namespace reach::engine_detail
