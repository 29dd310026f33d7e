#pragma once
/// \file
/// Bringing a Simulation to static equilibrium quickly, by FIRE (Bitzek, Koskinen, Gahler,
/// Moseler and Gumbsch 2006, Phys. Rev. Lett. 97, 170201): the particles keep their
/// momentum while the forces do positive work, their velocities turned a little towards
/// the forces each time, and stop dead as soon as the work turns negative. Near jamming
/// this settles in far fewer steps than damping alone, whose creep slows as the packing
/// stiffens. For preparing specimens: the path to equilibrium is not physical.

#include <atomic>
#include <cstdint>

#include "dem/simulation.hpp"

namespace soilfabric::dem {

struct EquilibriumTarget {
  /// Done when Simulation::unbalancedForceRatio() is below this (-).
  double unbalanced_force = 0.01;
  std::int64_t max_steps = 20000;             ///< Safety net (steps).
  const std::atomic<bool>* cancel = nullptr;  ///< Checked every few dozen steps.
};

struct EquilibriumResult {
  std::int64_t steps = 0;         ///< Steps run.
  double unbalanced_force = 0.0;  ///< The ratio reached (-).
  bool reached = false;           ///< Below the target.
  bool cancelled = false;
  StepStatus status;  ///< Not ok if the engine's guard stopped a step.
};

/// Runs `sim` with FIRE's velocity control until the target ratio or the step limit.
/// Walls move as they are set (fix them first for equilibrium at a given volume).
EquilibriumResult relaxToEquilibrium(Simulation& sim, const EquilibriumTarget& target);

}  // namespace soilfabric::dem
