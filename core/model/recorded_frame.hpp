#pragma once
/// \file
/// A run's state at one frame time, as result files keep it for viewers (/frames, and the
/// XDMF's temporal collections): where every particle was and how it moved, and which
/// particle-particle contacts carried what force. Constant per-particle values (radius,
/// density, interval, class) stay in /particles.

#include <cstdint>
#include <vector>

#include "model/contact_set.hpp"
#include "model/particle_set.hpp"

namespace soilfabric {

struct RecordedFrame {
  double time = 0.0;                     ///< Simulated time (s).
  std::vector<Vec3> position;            ///< Particle centres (m), in id order.
  std::vector<Vec3> velocity;            ///< Particle velocities (m/s), in id order.
  std::vector<Vec3> angular_velocity;    ///< Particle angular velocities (rad/s), in id order.
  std::vector<std::int32_t> pair_nodes;  ///< Two particle ids per particle-particle contact.
  std::vector<double> pair_fn;           ///< Normal force of each of those contacts (N).
  std::vector<double> pair_ft;           ///< Tangential force magnitude of each (N).
  bool operator==(const RecordedFrame&) const = default;
};

/// The frame of `particles` and `contacts` (wall contacts are left out) at `time`.
RecordedFrame recordFrame(double time, const ParticleSet& particles,
                          const std::vector<ContactRow>& contacts);

/// How many output intervals lie between two frames: frame_every / output_every rounded,
/// at least 1; 0 when frame_every is 0 (no frames).
std::int64_t outputsPerFrame(double frame_every, double output_every);

}  // namespace soilfabric
