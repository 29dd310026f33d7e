#pragma once
/// \file
/// Particle state as structure-of-arrays: one contiguous array per quantity, so hot loops
/// vectorise and threads split them cleanly. Index i is particle id i throughout.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"

namespace soilfabric {

/// Fabric class of a particle after analysis.
enum class FabricClass : std::int8_t { Unknown = -1, LooseParticle = 0, PrimaryFabric = 1 };

/// "PF", "LP" or "" (not analysed).
const char* fabricClassName(FabricClass c);

/// A set of spheres.
struct ParticleSet {
  std::vector<Vec3> position;          ///< Centre (m), container centre at the origin.
  std::vector<Vec3> velocity;          ///< Translational velocity (m/s).
  std::vector<Vec3> angular_velocity;  ///< Angular velocity (rad/s).
  std::vector<double> radius;          ///< Radius (m).
  std::vector<double> density;         ///< Grain density (kg/m^3).
  std::vector<std::int32_t> interval;  ///< GSD interval index (0 coarsest), -1 if none.
  std::vector<FabricClass> fabric;     ///< PF / LP after analysis, Unknown before.
  std::vector<std::uint8_t> fixed;     ///< 1 for particles that never move.

  std::size_t size() const { return radius.size(); }
  bool empty() const { return radius.empty(); }
  /// Resizes every array to `n`, new particles at rest, unfixed, no interval.
  void resize(std::size_t n);
  /// Makes room in every array for `n` particles, without adding any.
  void reserve(std::size_t n);
  /// Appends one particle at rest.
  void add(const Vec3& x, double r, double rho, std::int32_t interval_index);
  /// Mass of particle i (kg).
  double mass(std::size_t i) const;
  /// True when every array has size() entries.
  bool consistent() const;

  bool operator==(const ParticleSet&) const = default;
};

}  // namespace soilfabric
