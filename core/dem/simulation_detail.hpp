#pragma once
/// \file
/// Internals shared by the Simulation's source files (simulation.cpp: set-up, steps and
/// state; simulation_forces.cpp: the force loops; simulation_lists.cpp: the neighbour and
/// wall lists): when loops go parallel, and the
/// fixed chunks that keep parallel sums and lists thread-count independent.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace soilfabric::dem::detail {

// Below this many particles a parallel region costs more than it saves.
inline constexpr std::size_t kParallelFrom = 2048;

// Parallel loops that produce sums or lists work on fixed chunks of this many items, the
// chunks' results combined in chunk order: the same bits for any thread count.
inline constexpr std::size_t kChunk = 4096;

inline std::size_t chunkCount(std::size_t n) { return (n + kChunk - 1) / kChunk; }

// sum over k < n of term(k), summed chunk by chunk (deterministic, see kChunk).
template <typename Term>
double chunkedSum(std::size_t n, Term&& term) {
  const std::size_t chunks = chunkCount(n);
  std::vector<double> partial(chunks, 0.0);
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::size_t c = 0; c < chunks; ++c) {
    double sum = 0.0;
    for (std::size_t k = c * kChunk, end = std::min(n, k + kChunk); k < end; ++k) sum += term(k);
    partial[c] = sum;
  }
  double total = 0.0;
  for (double v : partial) total += v;
  return total;
}

// pair_overlap_ of a listed pair not computed since its springs were carried over.
inline constexpr double kSpringsCarried = -1.0;

}  // namespace soilfabric::dem::detail
