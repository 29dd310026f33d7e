#pragma once
/// \file
/// A set of faces of the packing front, each three obstacle ids in any order: which faces
/// are closed (interior). Open addressing in one flat array, since the front asks about
/// faces several times per placed sphere and node-based sets spend that time chasing
/// pointers; the slots go by the newest member, for the cache (hash()).

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/huge_page_allocator.hpp"

namespace soilfabric {

class FaceSet {
 public:
  using Face = std::array<std::int32_t, 3>;

  /// Adds the face (v[0], v[1], v[2]) in any order; no effect if present.
  void insert(const Face& v) {
    if (4 * (size_ + 1) > 3 * slots_.size()) grow();
    place(sorted(v));
  }

  /// Whether the face (v[0], v[1], v[2]), in any order, was added.
  bool contains(const Face& v) const {
    if (slots_.empty()) return false;
    const Face key = sorted(v);
    for (std::size_t i = hash(key) & mask();; i = (i + 1) & mask()) {
      if (same(slots_[i], key)) return true;
      if (slots_[i][0] == kEmpty) return false;
    }
  }

  std::size_t size() const { return size_; }

 private:
  // Obstacle ids are >= -1 - (walls): this one is never used.
  static constexpr std::int32_t kEmpty = std::numeric_limits<std::int32_t>::min();

  static Face sorted(Face v) {
    std::sort(v.begin(), v.end());
    return v;
  }
  // The slot follows the face's newest member (its largest id), four slots per id, the
  // other two members choosing among them. The front asks about faces of spheres placed a
  // moment ago, and placed near each other: their slots lie together and stay cached,
  // where a scrambling hash spread them over a table as large as the specimen.
  static std::size_t hash(const Face& k) {
    const std::uint32_t others = static_cast<std::uint32_t>(k[0]) * 0x9E3779B1u ^
                                 static_cast<std::uint32_t>(k[1]) * 0x85EBCA77u;
    return (static_cast<std::size_t>(static_cast<std::uint32_t>(k[2])) << 2) + (others >> 30);
  }
  // Element by element: std::array's == calls memcmp, which costs more than the probe.
  static bool same(const Face& a, const Face& b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  std::size_t mask() const { return slots_.size() - 1; }

  void place(const Face& key) {
    std::size_t i = hash(key) & mask();
    for (; slots_[i][0] != kEmpty; i = (i + 1) & mask()) {
      if (same(slots_[i], key)) return;
    }
    slots_[i] = key;
    ++size_;
  }

  void grow() {
    auto old = std::move(slots_);
    slots_.assign(std::max<std::size_t>(64, 2 * old.size()), Face{kEmpty, kEmpty, kEmpty});
    size_ = 0;
    for (const Face& key : old) {
      if (key[0] != kEmpty) place(key);
    }
  }

  std::vector<Face, HugePageAllocator<Face>> slots_;  // capacity a power of two, at most 3/4 full
  std::size_t size_ = 0;
};

}  // namespace soilfabric
