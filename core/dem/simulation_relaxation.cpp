// What an energy minimiser needs of a Simulation between steps (FIRE, equilibrium.hpp): the
// power of the forces, steering the velocities along the forces, and a full stop.

#include <cmath>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "dem/simulation.hpp"
#include "dem/simulation_detail.hpp"

namespace soilfabric::dem {

using detail::chunkedSum;
using detail::kParallelFrom;

double Simulation::power() const {
  return chunkedSum(p_.size(), [&](std::size_t i) {
    return p_.fixed[i] != 0 ? 0.0 : force_[i].dot(p_.velocity[i]);
  });
}

void Simulation::steerAlongForces(double alpha) {
  // In mass-weighted coordinates (u = sqrt(m) v, g = F / sqrt(m)) every particle has unit
  // mass, and the mix of u with |u| g / |g| can only lower the kinetic energy |u|^2 / 2.
  // Mixing v with |v| F / |F| instead hands heavy grains, whose forces are large, more
  // energy than the light ones give up: the engine's guard stopped a 70,849-grain wide
  // grading within 50 steps.
  const std::size_t n = p_.size();
  const double u2 = chunkedSum(n, [&](std::size_t i) {
    return p_.fixed[i] != 0 ? 0.0 : mass_[i] * p_.velocity[i].squaredNorm();
  });
  const double g2 = chunkedSum(n, [&](std::size_t i) {
    return p_.fixed[i] != 0 ? 0.0 : inv_mass_[i] * force_[i].squaredNorm();
  });
  if (!(g2 > 0.0)) return;
  const double scale = alpha * std::sqrt(u2 / g2);
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.fixed[i] != 0) continue;
    p_.velocity[i] = (1.0 - alpha) * p_.velocity[i] + scale * inv_mass_[i] * force_[i];
  }
}

void Simulation::stopParticles() {
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::size_t i = 0; i < n; ++i) {
    p_.velocity[i] = Vec3::Zero();
    p_.angular_velocity[i] = Vec3::Zero();
  }
}

void Simulation::setNormalRestitution(std::optional<double> e) {
  if (e && !(*e > 0.0 && *e <= 1.0)) {
    throw InputError::field("restitution", formatShort(*e), "must be in (0, 1]");
  }
  settings_.particle.restitution = e ? e : made_particle_restitution_;
  settings_.wall.restitution = e ? e : made_wall_restitution_;
  const NormalDamping wall_damping(settings_.wall), pair_damping(settings_.particle);
  for (std::size_t i = 0; i < p_.size(); ++i) wall_gn_[i] = wall_damping(mass_[i]);
  for (std::size_t k = 0; k < pair_gn_.size(); ++k) pair_gn_[k] = pair_damping(pair_m_eff_[k]);
  features_ = contactFeatures(settings_);
}

}  // namespace soilfabric::dem
