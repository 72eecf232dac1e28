// FNV-1a, 64 bit: a stable hash for cache keys and file checksums.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace jist {

inline uint64_t Fnv1a(const void* data, size_t size, uint64_t h = 0xcbf29ce484222325ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

inline uint64_t Fnv1a(std::string_view s, uint64_t h = 0xcbf29ce484222325ULL) {
  return Fnv1a(s.data(), s.size(), h);
}

}  // namespace jist
