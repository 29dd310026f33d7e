#pragma once
/// \file
/// Choosing and checking the time step of a DEM run.

#include "model/particle_set.hpp"
#include "scene/scene.hpp"

namespace soilfabric::dem {

struct TimeStepChoice {
  double dt = 0.0;            ///< Step used (s).
  double stable_limit = 0.0;  ///< sqrt(2 m_min / k_max) (s).
  bool automatic = false;     ///< true when time.dt is "auto".
  bool above_limit = false;   ///< A user step above the limit, allowed by dt_check "warn".
};

/// The step of `time` for `particles` with stiffest spring `k_max` (N/m): "auto" gives
/// dt_safety sqrt(m_min / k_max). Throws InputError naming time.dt, the value and the limit
/// if a given step exceeds the stable limit and time.dt_check is "error".
TimeStepChoice chooseTimeStep(const ParticleSet& particles, const TimeSection& time, double k_max);

/// The stiffest spring of a contact section (N/m): max of kn and kt, particles and walls.
double stiffest(const ContactSection& contact);

}  // namespace soilfabric::dem
