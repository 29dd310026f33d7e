#pragma once
/// \file
/// Simulation::forEachThreadRun, shared by the force loops (simulation_forces.cpp) and the
/// integration (simulation.cpp): each thread runs every phase on its own run of particles,
/// the runs sized by the threads' measured speeds (thread_shares.hpp).

#include <omp.h>

#include "dem/simulation.hpp"

namespace soilfabric::dem {

template <typename... Phases>
void Simulation::forEachThreadRun(Phases&&... phases) {
  const int team = omp_get_max_threads();
  shares_.use(team);
  const std::size_t n = p_.size();
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    // A smaller team than planned (nested, limited) splits evenly and measures nothing.
    const bool planned = threads == team;
    const std::size_t first = planned ? shares_.bound(t, n) : n * t / threads,
                      last = planned ? shares_.bound(t + 1, n) : n * (t + 1) / threads;
    double busy = 0.0;
    bool after_first = false;
    const auto run = [&](auto& phase) {
      if (after_first) {
#pragma omp barrier
      }
      after_first = true;
      const double start = omp_get_wtime();
      phase(first, last);
      busy += omp_get_wtime() - start;
    };
    (run(phases), ...);
    if (planned) shares_.record(t, busy);
  }
  shares_.rebalance();
}

}  // namespace soilfabric::dem
