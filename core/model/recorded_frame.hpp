#pragma once
/// \file
/// A run's state at one frame time, as result files keep it for viewers (/frames, and the
/// XDMF's temporal collections): where every particle was and how it moved, and which
/// particle-particle contacts carried what force. Constant per-particle values (radius,
/// density, interval, class) stay in /particles. FrameRecorder keeps a run's frames
/// within a memory budget.

#include <cstddef>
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

  std::size_t bytes() const;  ///< Memory its arrays hold.
};

/// The frame of `particles` and `contacts` (wall contacts are left out) at `time`.
RecordedFrame recordFrame(double time, const ParticleSet& particles,
                          const std::vector<ContactRow>& contacts);

/// Most memory a run's frames may hold (bytes) before they are thinned.
inline constexpr std::size_t kFrameMemoryBudget = std::size_t{256} << 20;

/// The frames of a run: one at the first sample and then every `outputs_per_frame`
/// samples. When they would hold more than the budget, every other frame is dropped (the
/// first is kept) and the interval doubles, so a large specimen cannot exhaust memory;
/// the final state is always added.
struct FrameRecorder {
  /// frame_every / output_every rounded, at least 1; 0 (no frames) when frame_every is 0.
  FrameRecorder(double frame_every, double output_every,
                std::size_t budget_bytes = kFrameMemoryBudget);
  FrameRecorder(std::vector<RecordedFrame> kept, std::int64_t every, std::size_t budget_bytes);

  /// Whether the sample of index `sample` (from 0) is a frame time.
  bool dueAt(std::int64_t sample) const;
  /// Adds the frame of a due sample, thinning the frames if they exceed the budget.
  void add(RecordedFrame frame);
  /// Adds the final state unless it is already the last frame (or frames are off); the
  /// frame is copied out of the state only when it is added.
  void addFinal(double time, const ParticleSet& particles, const std::vector<ContactRow>& contacts);

  std::vector<RecordedFrame> frames;   ///< In time order.
  std::int64_t outputs_per_frame = 0;  ///< Current interval in samples; 0: no frames.
  std::size_t budget = kFrameMemoryBudget;
};

}  // namespace soilfabric
