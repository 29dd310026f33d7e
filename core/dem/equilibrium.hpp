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
#include <functional>
#include <limits>
#include <optional>

#include "dem/simulation.hpp"

namespace soilfabric::dem {

/// A plane wall that takes part in the minimisation as a free piston: pressed into the
/// particles by a constant load and pushed back by theirs, it finds the height at which
/// they carry that load (FIRE with a cell degree of freedom, as for minimising at constant
/// pressure). Its velocity is steered and stopped with the particles'.
struct Piston {
  std::size_t wall = 0;    ///< Index of a plane wall; its servo, if any, is replaced.
  double load = 0.0;       ///< Load it presses the particles with (N), > 0.
  double mass = 0.0;       ///< Its inertia in the minimisation (kg), > 0.
  double max_speed = 0.0;  ///< Speed limit (m/s), > 0.
  /// How far it may advance along its normal (m); it stops there and the run ends.
  double max_travel = std::numeric_limits<double>::infinity();
};

struct EquilibriumTarget {
  /// Done when Simulation::unbalancedForceRatio() is below this (-), and a piston's load
  /// is within this fraction of its set load.
  double unbalanced_force = 0.01;
  /// If > 0, also done as soon as the elastic energy (Simulation::elasticEnergy) is at or
  /// below this (J): for unloading, where what counts is that the overlaps are gone.
  double elastic_energy = 0.0;
  /// If above the simulation's step (s): FIRE's adaptive step, grown by 10 % per update
  /// while the forces do work, up to this, and halved whenever they stop doing it. The
  /// simulation's own step is restored at the end.
  double max_dt = 0.0;
  std::int64_t max_steps = 20000;             ///< Safety net (steps).
  const std::atomic<bool>* cancel = nullptr;  ///< Checked every few dozen steps.
  std::optional<Piston> piston;               ///< None: walls move as they are set.
  /// If set, the contacts' normal damping while minimising is that of this restitution
  /// coefficient (Simulation::setNormalRestitution), restored at the end. The equilibrium
  /// is the same; the path is damped, so that nearly elastic grains knocked loose by a
  /// piston settle instead of flying on.
  std::optional<double> restitution;
  /// Called at every equilibrium check (every 50 steps) with the unbalanced force ratio
  /// just measured (-), for progress and live views.
  std::function<void(const Simulation&, double unbalanced_force)> on_check;
};

struct EquilibriumResult {
  std::int64_t steps = 0;         ///< Steps run.
  double unbalanced_force = 0.0;  ///< The ratio reached (-).
  bool reached = false;           ///< In equilibrium, or below the elastic energy set.
  bool piston_stopped = false;    ///< The piston advanced its max_travel and stopped there.
  bool cancelled = false;
  StepStatus status;  ///< Not ok if the engine's guard stopped a step.
};

/// Runs `sim` with FIRE's velocity control until the target ratio, the piston's stop or
/// the step limit. Other walls move as they are set (fix them for equilibrium at a given
/// volume). Throws InputError for a piston that is not a plane wall of `sim` or whose
/// load, mass or speed is not > 0.
EquilibriumResult relaxToEquilibrium(Simulation& sim, const EquilibriumTarget& target);

}  // namespace soilfabric::dem
