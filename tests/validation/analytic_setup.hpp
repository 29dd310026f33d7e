#pragma once
/// \file
/// Shared set-up of the analytic DEM validations: grain density, sphere mass and a
/// frictionless, undamped contact law whose every term is known.

#include <cmath>
#include <numbers>
#include <optional>

#include "dem/simulation.hpp"

namespace soilfabric::test {

inline constexpr double kDensity = 2650.0;  ///< kg/m^3

/// Mass of a sphere of radius r (m) at kDensity (kg).
inline double mass(double r) { return kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// Normal springs of stiffness kn (N/m) only, for particles and walls, tension allowed,
/// time step dt (s).
inline dem::SimulationSettings frictionless(double kn, double dt) {
  dem::SimulationSettings s;
  s.particle = {kn, 0.0, 0.0, 0.0, 0.0, std::nullopt, true};
  s.wall = s.particle;
  s.dt = dt;
  return s;
}

}  // namespace soilfabric::test
