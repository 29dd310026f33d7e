#pragma once
/// \file
/// The HDF5 groups result files and checkpoints share: particle arrays and time series
/// (layout in docs/file-formats.md), and Vec3 arrays as N x 3 doubles.

#include <string>
#include <vector>

#include "io/hdf5_file.hpp"
#include "model/contact_set.hpp"
#include "model/particle_set.hpp"
#include "model/recorded_frame.hpp"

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

/// The name of frame `index`'s group inside /frames ("frame_000000", ...).
std::string frameGroupName(std::size_t index);

/// The /frames group: `time` (s) and one group per frame with `position`, `velocity`,
/// `angular_velocity` (particles x 3) and `pair_nodes` (M x 2 particle ids), `pair_fn`,
/// `pair_ft` (N). Reading throws
/// InputError naming `context` for a frame that does not hold `particles` particles, a
/// non-finite value, a contact naming no particle or times that go back.
void writeFrames(hid_t file, const std::vector<RecordedFrame>& frames);
std::vector<RecordedFrame> readFrames(hid_t file, std::size_t particles,
                                      const std::string& context);

}  // namespace soilfabric::result_groups
