#pragma once
/// \file
/// A Frame: one immutable picture of a specimen at a moment (particles, walls, contacts,
/// classification). The simulation publishes Frames; files, analysis and the renderer
/// read them and never the live arrays (docs/ARCHITECTURE.md).

#include <string>
#include <vector>

#include "model/contact_set.hpp"
#include "model/particle_set.hpp"
#include "model/wall_state.hpp"

namespace soilfabric {

struct Frame {
  std::string stage;                 ///< What produced it: "packing", "compaction", "analysis", ...
  double time = 0.0;                 ///< Simulated time (s); 0 for a packing.
  ParticleSet particles;             ///< With `fabric` set once analysed.
  std::vector<ContactRow> contacts;  ///< Empty before a simulation.
  std::vector<WallState> walls;      ///< Plane walls (the cell, or the container).
  /// Representative diameter of each GSD interval (m), coarsest first; empty if unknown.
  std::vector<double> interval_diameters;
};

}  // namespace soilfabric
