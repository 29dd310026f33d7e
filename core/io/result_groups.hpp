#pragma once
/// \file
/// The HDF5 groups result files and checkpoints share: particle arrays and time series
/// (layout in docs/file-formats.md), and Vec3 arrays as N x 3 doubles.

#include <string>
#include <vector>

#include "io/hdf5_file.hpp"
#include "model/contact_set.hpp"
#include "model/particle_set.hpp"

namespace soilfabric::result_groups {

/// Vec3 arrays as N x 3 row-major doubles, and back.
std::vector<double> flatten(const std::vector<Vec3>& v);
std::vector<Vec3> unflatten(const std::vector<double>& flat);

/// The /particles group. Reading throws InputError naming `context` for missing or
/// impossible values (non-finite state, radius or density <= 0, unknown class).
void writeParticles(hid_t file, const ParticleSet& ps);
ParticleSet readParticles(hid_t file, const std::string& context);

/// The /time_series group. Throws InputError for columns of different lengths.
void writeTimeSeries(hid_t file, const TimeSeries& series);
TimeSeries readTimeSeries(hid_t file, const std::string& context);

}  // namespace soilfabric::result_groups
