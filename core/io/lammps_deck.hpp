#pragma once
/// \file
/// LAMMPS export (docs/lammps.md): a packed specimen as a LAMMPS data file plus an input
/// deck that runs the scene's oedometric compaction with pair gran/hooke/history, for runs
/// on a cluster (`lmp -in in.oedometer`, `mpirun -np N lmp -in in.oedometer`). The deck
/// writes dumps that io/lammps_import.hpp reads back for the PF analysis.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/contact_parameters.hpp"
#include "io/result_file.hpp"
#include "scene/scene.hpp"

namespace soilfabric {

/// File names inside an export directory.
inline constexpr const char* kLammpsDataFile = "specimen.data";
inline constexpr const char* kLammpsDeckFile = "in.oedometer";
inline constexpr const char* kLammpsSpecimenFile = "specimen.h5";  ///< Copy of the input.
inline constexpr const char* kLammpsManifestFile = "soilfabric-lammps.json";
inline constexpr const char* kLammpsFinalAtomsFile = "final-atoms.dump";
inline constexpr const char* kLammpsFinalContactsFile = "final-contacts.dump";
inline constexpr const char* kLammpsEndFile = "lammps-end.txt";
inline constexpr const char* kLammpsSeriesFile = "series.txt";
/// Format tag of the manifest.
inline constexpr const char* kLammpsManifestFormat = "soilfabric-lammps/1";

/// What an export wrote and what the deck will do.
struct LammpsExport {
  std::size_t particles = 0;  ///< Grains in the data file (the piston marker not counted).
  double dt = 0.0;            ///< Time step of the deck (s), as SoilFabric would choose.
  std::int64_t steps = 0;     ///< Default step cap of the deck (`-var steps N` overrides).
  /// Parts of the scene LAMMPS's gran/hooke/history cannot reproduce, one sentence each
  /// (rolling resistance, restitution-based damping, wall tension): the deck runs
  /// without them.
  std::vector<std::string> differences;
};

/// "hooke/history Kn Kt Gn Gt mu 1": the law of `c` as pair gran/hooke/history and fix
/// wall/gran take it, with normal damping `gn` (1/s, times the effective mass).
std::string lammpsHookeLaw(const dem::ContactParameters& c, double gn);

/// "pair_style gran/hooke/history ... [limit_damping]" and "pair_coeff * *" for the grain
/// pairs of law `c` with normal damping `gn` (1/s); limit_damping unless c.tension.
std::string lammpsPairStyle(const dem::ContactParameters& c, double gn);

/// The opening of a plain granular run (SI, atom_style sphere, fixed boundaries): reads
/// `data_file`, lists pairs within `skin` (m) checked every step, the grain law `c` with
/// damping c.gn (lammpsPairStyle) and the time step `dt` (s). Walls, integration and run
/// follow it.
std::string lammpsRunHead(const std::string& data_file, double skin,
                          const dem::ContactParameters& c, double dt);

/// A LAMMPS data file (atom_style sphere, SI) of `particles` in the box [lo, hi] (m):
/// atom i + 1 of type interval + 1 (`grain_types` for a grain of no interval), with
/// diameter, density, position and velocities. `marker`: one more atom, of type
/// grain_types + 1, at that point (the deck's piston marker).
std::string lammpsDataFile(const ParticleSet& particles, const Vec3& lo, const Vec3& hi,
                           int grain_types, const std::optional<Vec3>& marker);

/// Writes kLammpsDataFile, kLammpsDeckFile, kLammpsSpecimenFile and kLammpsManifestFile
/// into `dir` (created if missing; existing files of these names are replaced, each
/// atomically). `specimen` must be a packed specimen, `scene` its scene (with an
/// oedometer in stress or velocity mode and a box container). Throws InputError for what
/// the deck cannot express (a cylinder cell, fixed particles, an empty specimen) and Error
/// on I/O failure.
LammpsExport exportLammps(const ResultFile& specimen, const Scene& scene, const std::string& dir);

}  // namespace soilfabric
