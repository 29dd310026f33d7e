#pragma once
/// \file
/// Simulation::forEachThreadRun, shared by the force loops (simulation_forces.cpp) and the
/// integration (simulation.cpp): each thread runs every phase on its own run of particles,
/// the runs sized by the threads' measured speeds (thread_shares.hpp): the particle passes
/// by one split, the pair phase before them by a split of its own.

#include <omp.h>

#include "dem/simulation.hpp"

namespace soilfabric::dem {

template <typename... Phases>
void Simulation::forEachThreadRun(Phases&&... phases) {
  const int team = omp_get_max_threads();
  constexpr std::size_t kPhases = sizeof...(Phases);
  shares_.use(team);
  lead_shares_.use(team);
  const std::size_t n = p_.size();
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    // A smaller team than planned (nested, limited) splits evenly and measures nothing.
    const bool planned = threads == team;
    double busy = 0.0, lead_busy = 0.0;
    std::size_t p = 0;
    const auto run = [&](auto& phase) {
      if (p > 0) {
#pragma omp barrier
      }
      // The last phase is the particles' own (the drift's split); the ones before it have
      // a split of their own, so that a thread slower on the pairs and faster on its
      // particles does not wait at both barriers.
      const bool last_phase = p + 1 == kPhases;
      const ThreadShares& split = last_phase ? shares_ : lead_shares_;
      const std::size_t first = planned ? split.bound(t, n) : n * t / threads,
                        last = planned ? split.bound(t + 1, n) : n * (t + 1) / threads;
      const double start = omp_get_wtime();
      phase(first, last);
      (last_phase ? busy : lead_busy) += omp_get_wtime() - start;
      ++p;
    };
    (run(phases), ...);
    if (planned) {
      shares_.record(t, busy);
      if (kPhases > 1) lead_shares_.record(t, lead_busy);
    }
  }
  shares_.rebalance();
  if (kPhases > 1) lead_shares_.rebalance();
}

}  // namespace soilfabric::dem
