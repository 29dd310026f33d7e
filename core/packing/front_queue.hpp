#pragma once
/// \file
/// The complete fill's front: open faces by priority, smallest first. A four-ary heap:
/// half the levels of a binary one, and a node's four children share one cache line, so
/// taking the next face reads half as many lines of a queue as large as the front.
/// Entries are unique (the face index breaks ties), so the order taken is the same as
/// any other exact priority queue's.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/huge_page_allocator.hpp"

namespace soilfabric {

class FrontQueue {
 public:
  struct Entry {
    double priority = 0.0;   ///< smaller first (see frontOrder())
    std::int32_t face = -1;  ///< index of the face; breaks ties
    bool operator<(const Entry& o) const {
      return priority < o.priority || (priority == o.priority && face < o.face);
    }
  };

  bool empty() const { return slots_.size() == kOffset; }
  std::size_t size() const { return slots_.size() - kOffset; }
  const Entry& top() const { return slots_[kOffset]; }

  void push(const Entry& e) {
    slots_.push_back(e);
    std::size_t at = size() - 1;
    while (at > 0) {
      const std::size_t parent = (at - 1) / kArity;
      if (!(e < node(parent))) break;
      node(at) = node(parent);
      at = parent;
    }
    node(at) = e;
  }

  void pop() {
    const Entry last = slots_.back();
    slots_.pop_back();
    const std::size_t n = size();
    if (n == 0) return;
    std::size_t at = 0;
    for (;;) {
      const std::size_t first = kArity * at + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + kArity < n ? first + kArity : n;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (node(c) < node(best)) best = c;
      }
      if (!(node(best) < last)) break;
      node(at) = node(best);
      at = best;
    }
    node(at) = last;
  }

 private:
  static constexpr std::size_t kArity = 4;
  // Node p sits at slot p + 3, so the children 4p+1..4p+4 fill slots 4(p+1)..4(p+1)+3:
  // one aligned group of four 16-byte entries, one 64-byte line.
  static constexpr std::size_t kOffset = kArity - 1;
  Entry& node(std::size_t p) { return slots_[p + kOffset]; }
  const Entry& node(std::size_t p) const { return slots_[p + kOffset]; }

  std::vector<Entry, HugePageAllocator<Entry>> slots_ =
      std::vector<Entry, HugePageAllocator<Entry>>(kOffset);
};

}  // namespace soilfabric
