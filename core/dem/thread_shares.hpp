#pragma once
/// \file
/// Static work split between threads that follows their measured speed. Each thread keeps
/// the same run of particles from step to step (its data stays in its core's cache, which
/// a dynamic schedule loses: two threads ran a quarter slower with one, docs/benchmarks.md), and
/// the runs' lengths follow how fast each thread got through its last ones, so a slower core (a
/// shared virtual CPU, a busy neighbour) gets less instead of holding the others up at every
/// barrier. Where the bounds fall changes no result: every item is computed on its own.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace soilfabric::dem {

class ThreadShares {
 public:
  /// Makes the split for `threads` threads (equal shares when the count changes).
  void use(int threads) {
    if (static_cast<int>(share_.size()) == threads) return;
    share_.assign(static_cast<std::size_t>(threads), 1.0 / threads);
    seconds_.assign(static_cast<std::size_t>(threads), 0.0);
    recorded_ = 0;
  }
  /// First item of thread t's run out of n (t = thread count gives n).
  std::size_t bound(int t, std::size_t n) const {
    if (t >= static_cast<int>(share_.size())) return n;
    double before = 0.0;
    for (int s = 0; s < t; ++s) before += share_[static_cast<std::size_t>(s)];
    return std::min(n, static_cast<std::size_t>(before * static_cast<double>(n)));
  }
  /// Adds the time (s) thread t spent on its run; called by each thread for itself.
  void record(int t, double seconds) { seconds_[static_cast<std::size_t>(t)] += seconds; }
  /// After every thread has recorded: every kWindow calls, moves each share halfway to
  /// the one that would have made the threads finish together.
  void rebalance() {
    if (++recorded_ < kWindow) return;
    recorded_ = 0;
    double total = 0.0;
    std::vector<double> speed(share_.size());
    for (std::size_t t = 0; t < share_.size(); ++t) {
      speed[t] = share_[t] / std::max(seconds_[t], 1e-9);
      total += speed[t];
    }
    for (std::size_t t = 0; t < share_.size(); ++t) {
      share_[t] = 0.5 * share_[t] + 0.5 * speed[t] / total;
      seconds_[t] = 0.0;
    }
  }

 private:
  static constexpr int kWindow = 16;
  std::vector<double> share_;    // fraction of the items per thread, summing to 1
  std::vector<double> seconds_;  // time per thread since the last rebalance (s)
  int recorded_ = 0;
};

}  // namespace soilfabric::dem
