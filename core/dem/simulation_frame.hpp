#pragma once
/// \file
/// A Frame of a running simulation, for live views: its particles, contacts and walls.

#include <string>

#include "dem/simulation.hpp"
#include "model/frame.hpp"

namespace soilfabric::dem {

/// The current state of `sim` as a Frame labelled `stage`, its walls with their loads.
/// Particle intervals and classes are those the simulation was given.
Frame simulationFrame(const Simulation& sim, std::string stage);

}  // namespace soilfabric::dem
