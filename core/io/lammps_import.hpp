#pragma once
/// \file
/// LAMMPS import (docs/lammps.md): the dumps of a deck written by io/lammps_deck.hpp, read
/// back as a compaction state that the fabric analysis takes like one of SoilFabric's own.

#include <optional>
#include <string>

#include "io/result_file.hpp"

namespace soilfabric {

/// Which dumps to read; unset: the final state the deck writes (kLammpsFinalAtomsFile,
/// kLammpsFinalContactsFile in the export directory).
struct LammpsDumpPaths {
  std::optional<std::string> atoms;     ///< dump custom of all atoms (grains + marker).
  std::optional<std::string> contacts;  ///< dump local of the grain pairs.
};

/// A state file (stage "compaction") from the LAMMPS run in export directory `dir`: the
/// specimen copy gives sizes, densities, intervals and the grading; the atoms dump the
/// positions, velocities and wall contacts; the contacts dump the grain contacts (normal
/// normal and tangential force, overlap r_a + r_b - r); the piston marker the
/// piston's position; kLammpsSeriesFile the time series (final state only) and
/// kLammpsEndFile how the run ended ("settled" or "time-limit"). Throws InputError naming
/// the file for a missing or foreign manifest, a dump of another specimen (ids, radii),
/// non-finite values, or a contact between atoms that are not grains.
ResultFile importLammps(const std::string& dir, const LammpsDumpPaths& dumps = {});

}  // namespace soilfabric
