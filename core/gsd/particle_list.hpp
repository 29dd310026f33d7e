#pragma once
/// \file
/// From a grading curve and a specimen to the list of particles to pack: integer counts
/// per size interval, walking coarse to fine with the remainder carried down.

#include <cstdint>
#include <vector>

#include "geometry/container.hpp"
#include "gsd/equal_mass_intervals.hpp"

namespace soilfabric {

/// What the specimen is made of.
struct SpecimenMaterial {
  double porosity = 0.35;       ///< Target porosity n, in (0, 1) (-).
  double grain_density = 2650;  ///< Density of the solid grains rho_s (kg/m^3).
};

/// A size interval with its particle count and masses.
struct IntervalCount {
  SizeInterval interval;
  double particle_mass = 0.0;  ///< Mass of one sphere of diameter d (kg).
  std::int64_t count = 0;      ///< Number of particles of this interval (-).
  double mass_asked = 0.0;     ///< mass_fraction * solid mass (kg).
  double mass_realised = 0.0;  ///< count * particle_mass (kg).
};

/// The particle list: counts per interval, coarsest first.
struct ParticleList {
  std::vector<IntervalCount> intervals;
  double solid_mass = 0.0;       ///< M = V rho_s (1 - n) (kg).
  double realised_mass = 0.0;    ///< Sum of the realised interval masses (kg).
  double unrealised_mass = 0.0;  ///< M minus the realised mass, < one finest particle (kg).
  std::int64_t total_count = 0;  ///< Number of particles (-).

  /// Radii (m) of every particle, coarsest first, and the interval of each.
  std::vector<double> radii() const;
  std::vector<std::int32_t> intervalOfEach() const;
};

/// Largest particle list SoilFabric builds; beyond it a scene is almost surely a unit
/// mistake (mm for m), and the memory would run out before the user noticed.
inline constexpr std::int64_t kMaxParticles = 50'000'000;

/// Builds the particle list for `intervals` in `container` at `material`.
/// Throws InputError naming the field if the porosity is not in (0, 1), the density is
/// not > 0, the largest grain does not fit the container, or the list would exceed
/// kMaxParticles.
ParticleList buildParticleList(const std::vector<SizeInterval>& intervals,
                               const Container& container, const SpecimenMaterial& material);

}  // namespace soilfabric
