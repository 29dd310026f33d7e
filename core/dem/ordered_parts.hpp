#pragma once
/// \file
/// OrderedParts: a list made in parallel, one part per thread, whose parts joined in order
/// are the same list whatever the thread count, and whose storage is kept from one build
/// to the next (a list rebuilt every few steps then writes into memory it already owns,
/// instead of faulting in fresh pages on every build).

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace soilfabric::dem {

/// Sizes `v` to `n` items for a list rebuilt every few builds, its contents to be
/// rewritten: the storage is kept while it fits, grown a sixteenth beyond `n` when it must
/// grow (not doubled, as a plain resize would), and given back when it holds more than
/// half as much again as needed (the list shrank for good). The contents are then unset.
template <typename T>
void resizeStorage(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity() || v.capacity() > n + n / 2 + 256) {
    std::vector<T> fresh;
    fresh.reserve(n + n / 16);
    v.swap(fresh);
  }
  v.resize(n);
}

/// The same for a vector just filled: storage more than half again its size is
/// trimmed to a sixteenth beyond it, the contents kept.
template <typename T>
void trimStorage(std::vector<T>& v) {
  const std::size_t n = v.size();
  if (v.capacity() <= n + n / 2 + 256) return;
  std::vector<T> tight;
  tight.reserve(n + n / 16);
  tight.assign(v.begin(), v.end());
  v.swap(tight);
}

template <typename Item>
class OrderedParts {
 public:
  /// Splits items [0, items) evenly into one part per thread (one part unless `parallel`)
  /// and fills part p by produce(first, end, part), appending what items [first, end)
  /// give, in order. The parts' storage is reused.
  template <typename Produce>
  void make(std::size_t items, bool parallel, Produce&& produce) {
    const std::size_t parts =
        parallel ? static_cast<std::size_t>(std::max(omp_get_max_threads(), 1)) : 1;
    parts_.resize(parts);
    first_.assign(parts + 1, 0);
    offset_.assign(parts + 1, 0);
    for (std::size_t p = 0; p <= parts; ++p) first_[p] = items * p / parts;
    const int team = static_cast<int>(parts);
#pragma omp parallel for schedule(static) num_threads(team) if (parts > 1)
    for (std::size_t p = 0; p < parts; ++p) {
      parts_[p].clear();
      produce(first_[p], first_[p + 1], parts_[p]);
      trimStorage(parts_[p]);
    }
    for (std::size_t p = 0; p < parts; ++p) offset_[p + 1] = offset_[p] + parts_[p].size();
  }

  /// How many parts the last make() had.
  std::size_t parts() const { return first_.empty() ? 0 : first_.size() - 1; }
  /// The items part p was made from: [firstItem(p), firstItem(p + 1)).
  std::size_t firstItem(std::size_t p) const { return first_[p]; }
  /// Where part p starts in the joined list, and the joined list's length (p = parts()).
  std::size_t offset(std::size_t p) const { return offset_[p]; }
  std::size_t size() const { return offset_.empty() ? 0 : offset_.back(); }
  const std::vector<Item>& part(std::size_t p) const { return parts_[p]; }

  /// for_each(p) for every part, in parallel (one thread a part) when there are several.
  template <typename ForEach>
  void forEachPart(ForEach&& for_each) const {
    const std::size_t parts = this->parts();
    const int team = static_cast<int>(std::max<std::size_t>(parts, 1));
#pragma omp parallel for schedule(static) num_threads(team) if (parts > 1)
    for (std::size_t p = 0; p < parts; ++p) for_each(p);
  }

  /// The joined list, written into `out` (resized: its storage is reused too).
  void joinInto(std::vector<Item>& out) const {
    resizeStorage(out, size());
    forEachPart([&](std::size_t p) {
      std::copy(parts_[p].begin(), parts_[p].end(),
                out.begin() + static_cast<std::ptrdiff_t>(offset_[p]));
    });
  }

  /// The storage held (bytes).
  std::size_t capacityBytes() const {
    std::size_t bytes = 0;
    for (const std::vector<Item>& part : parts_) bytes += part.capacity() * sizeof(Item);
    return bytes;
  }

 private:
  std::vector<std::vector<Item>> parts_;
  std::vector<std::size_t> first_, offset_;
};

}  // namespace soilfabric::dem
