#include "dem/equilibrium.hpp"

namespace soilfabric::dem {

EquilibriumResult relaxToEquilibrium(Simulation& sim, const EquilibriumTarget& target) {
  // FIRE's published defaults (N_min, f_alpha, alpha_start); the time step stays fixed,
  // since the engine's step is already near the lightest grain's limit.
  constexpr int kSteerEvery = 5;      // steps between updates: an update is up to four passes
  constexpr int kCheckEvery = 10;     // updates between equilibrium checks
  constexpr int kPositiveBefore = 5;  // N_min
  constexpr double kAlphaStart = 0.1, kAlphaShrink = 0.99;
  EquilibriumResult out;
  double alpha = kAlphaStart;
  int positive = 0;
  out.unbalanced_force = sim.unbalancedForceRatio();
  while (out.steps < target.max_steps) {
    if (out.unbalanced_force < target.unbalanced_force) {
      out.reached = true;
      break;
    }
    for (int update = 0; update < kCheckEvery; ++update) {
      out.status = sim.step(kSteerEvery);
      out.steps += kSteerEvery;
      if (!out.status.ok) return out;
      if (sim.power() > 0.0) {
        sim.steerAlongForces(alpha);
        if (++positive > kPositiveBefore) alpha *= kAlphaShrink;
      } else {
        sim.stopParticles();
        alpha = kAlphaStart;
        positive = 0;
      }
    }
    out.unbalanced_force = sim.unbalancedForceRatio();
    if (target.cancel != nullptr && target.cancel->load()) {
      out.cancelled = true;
      return out;
    }
  }
  out.reached = out.unbalanced_force < target.unbalanced_force;
  sim.stopParticles();
  return out;
}

}  // namespace soilfabric::dem
