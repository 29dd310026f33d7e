#pragma once
/// \file
/// Simulation::forEachThreadRun, shared by the force loops (simulation_forces.cpp) and the
/// integration (simulation.cpp): each thread works on its own run of particles,
/// the runs sized by the threads' measured speeds (thread_shares.hpp); a set too small for
/// threads, or one thread, is one run on the calling thread.

#include <omp.h>

#include "dem/simulation.hpp"
#include "dem/simulation_detail.hpp"

namespace soilfabric::dem {

template <typename Work>
void Simulation::forEachThreadRun(Work&& work) {
  const int team = omp_get_max_threads();
  const std::size_t n = p_.size();
  if (n <= detail::kParallelFrom || team <= 1) {
    const std::size_t whole[] = {0, n};
    work(ThreadRun{0, n, 0, whole});  // one run of every particle, on this thread
    return;
  }
  shares_.use(team);
  std::vector<std::size_t> planned_bounds(static_cast<std::size_t>(team) + 1);
  for (int t = 0; t <= team; ++t) planned_bounds[static_cast<std::size_t>(t)] = shares_.bound(t, n);
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    // A smaller team than planned (nested, limited) splits evenly and measures nothing.
    const bool planned = threads == team;
    std::vector<std::size_t> even;
    if (!planned) {
      for (int r = 0; r <= threads; ++r) even.push_back(n * static_cast<std::size_t>(r) / threads);
    }
    const std::vector<std::size_t>& bounds = planned ? planned_bounds : even;
    const double start = omp_get_wtime();
    work(ThreadRun{bounds[static_cast<std::size_t>(t)], bounds[static_cast<std::size_t>(t) + 1], t,
                   bounds});
    if (planned) shares_.record(t, omp_get_wtime() - start);
  }
  shares_.rebalance();
}

}  // namespace soilfabric::dem
