#pragma once
/// \file
/// Oedometric compaction (method.md, section 3): a packed specimen in a rigid cell, a box
/// or an upright cylinder (fixed base and side walls), loaded by the top wall as a piston,
/// stress-servoed or at a set speed, through one or more stress stages, with zero gravity by
/// default. A stage ends when, at five settling checks in a row (one every 200 steps), its stress
/// is held within the tolerance, the kinetic energy is below stop.kinetic_energy and the unbalanced
/// force ratio below stop.unbalanced_force (unless that is null). The run ends after the
/// last stage, or at the time limit (time.t_end or time.steps) as a safety net.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/simulation.hpp"
#include "model/contact_set.hpp"
#include "model/particle_set.hpp"
#include "model/recorded_frame.hpp"
#include "model/wall_state.hpp"
#include "scene/scene.hpp"

namespace soilfabric::oedometer {

/// Wall order of the cell, as in dem::containerWalls: the lateral walls (box: -x, +x, -y,
/// +y; cylinder: its curved side), then the base, then the piston.
inline constexpr std::size_t kBaseWall = 4;    ///< Base of a box cell.
inline constexpr std::size_t kPistonWall = 5;  ///< Piston of a box cell.

/// Settling is checked every this many steps (at most); a stage ends when its conditions
/// hold at kSettledChecks checks in a row. Exported decks (io/lammps_deck.hpp) use the same.
inline constexpr std::int64_t kSettlingCheckEvery = 200;
inline constexpr int kSettledChecks = 5;
/// Quasi-static loading: a minimised state that holds settles at the first kSettledChecks
/// checks of the scene's dynamics (13 of the 14 presets' runs of 2026-12-20). One not
/// settled after this many checks is still on its way (a loose specimen creeping under its
/// load, its unbalanced force ratio at 0.033 for ten minutes), and is minimised again.
inline constexpr int kConfirmChecks = 5 * kSettledChecks;

/// Why a compaction ended.
enum class CompactionEnd {
  Settled,    ///< Last stage's stress held within tolerance, kinetic energy below the limit.
  TimeLimit,  ///< time.t_end (or time.steps) reached first.
  Cancelled,  ///< The cancel flag was raised.
};
const char* compactionEndName(CompactionEnd end);  ///< "settled", "time-limit", "cancelled"

/// What the caller sees while it runs.
struct CompactionProgress {
  /// How far the run is (-, 0 to 1, never going back): the larger of the time limit's
  /// share used and the stages' way to settling (see the compaction's ProgressEstimate).
  /// A run that settles reaches 1 long before its time limit; before its end it shows at
  /// most 0.99.
  double fraction = 0.0;
  double time = 0.0;             ///< s
  double time_limit = 0.0;       ///< Where the run stops anyway: t_end in whole steps (s).
  int stage = 0;                 ///< Current stage, from 0.
  int stages = 1;                ///< Number of stages.
  double piston_stress = 0.0;    ///< Pa
  double target_stress = 0.0;    ///< Pa
  double kinetic_energy = 0.0;   ///< J
  double vertical_strain = 0.0;  ///< (H0 - H) / H0, > 0 compressed (-).
  /// Unbalanced force ratio at the last check (-), which must fall below
  /// stop.unbalanced_force to settle; 0 when the scene does not use that criterion.
  double unbalanced_force = 0.0;
};

/// Everything a compaction carries on: the simulation and where the loading is. Resuming
/// from it gives the same bytes as a run never stopped (io/checkpoint_file.hpp stores it).
struct CompactionCheckpoint {
  dem::SimulationCheckpoint simulation;
  int stage = 0;                        ///< Current stage, from 0.
  bool holding = false;                 ///< Velocity mode: target reached, piston stopped.
  int settled_checks = 0;               ///< Settling checks passed in a row.
  std::int64_t next_output = 0;         ///< Step of the next stored sample.
  std::int64_t next_check = 0;          ///< Step of the next settling check.
  std::int64_t minimised_at = 0;        ///< Step at which the stage's loading last ended.
  std::int64_t quasi_static_steps = 0;  ///< Steps of quasi-static loading so far.
  int quasi_static_minimisations = 0;   ///< Its minimisations so far.
  TimeSeries series;                    ///< Samples so far.
  std::vector<RecordedFrame> frames;    ///< Frames so far.
  std::int64_t outputs_per_frame = 0;   ///< Samples between frames now (FrameRecorder).
  bool operator==(const CompactionCheckpoint&) const = default;
};

struct CompactionControl {
  /// Called at settling checks (every few hundred steps), at most once per
  /// `progress_every` of wall-clock time, and at the end.
  std::function<void(const CompactionProgress&)> progress;
  std::chrono::milliseconds progress_every{50};
  /// Called at every output time with the running simulation (for frames, traces).
  std::function<void(const dem::Simulation&)> output;
  /// Called with the progress (as often) with the running simulation, for live views.
  std::function<void(const dem::Simulation&)> live;
  const std::atomic<bool>* cancel = nullptr;  ///< Checked every few hundred steps.
  /// Asked at every settling check whether to take a checkpoint now (for example, when
  /// some minutes of wall-clock time have passed); `checkpoint` then receives it.
  std::function<bool()> checkpoint_due;
  std::function<void(const CompactionCheckpoint&)> checkpoint;
};

struct CompactionResult {
  ParticleSet particles;             ///< Final state, ids as given.
  std::vector<ContactRow> contacts;  ///< Final contacts.
  std::vector<WallState> walls;      ///< Final cell walls with their loads and areas.
  TimeSeries series;                 ///< All oedometer columns filled.
  /// Every time.frame_every (or a multiple, to stay within kFrameMemoryBudget), the first
  /// and the final state; none if frame_every is 0.
  std::vector<RecordedFrame> frames;
  CompactionEnd end = CompactionEnd::TimeLimit;
  std::string end_reason;     ///< One sentence: which condition ended the run.
  double dt = 0.0;            ///< Time step used (s).
  bool dt_automatic = true;   ///< Whether it came from time.dt "auto".
  double stable_limit = 0.0;  ///< sqrt(2 m_min / k_max) (s).
  std::int64_t steps = 0;     ///< Steps run.
  /// Of them, steps of quasi-static loading (oedometer.loading), FIRE's rather than the
  /// scene's dynamics; 0 for dynamic loading.
  std::int64_t quasi_static_steps = 0;
  /// How many minimisations they were: one per stage, and one more each time a minimised
  /// specimen collapsed while the scene's dynamics confirmed it.
  int quasi_static_minimisations = 0;
};

/// Compacts `specimen` (a packed specimen, centred on the origin) in the oedometer of
/// `scene` (scene.oedometer, or its defaults when absent), with the scene's contact law,
/// gravity, time step and stop limit. The cell walls are the container's, moved out where
/// needed so that no particle starts overlapping one; the piston starts on the highest
/// grain. Throws InputError for a cylinder container, an empty specimen or a refused time
/// step, and Error (one sentence, with time and particle) if the run goes unstable.
CompactionResult compact(const ParticleSet& specimen, const Scene& scene,
                         const CompactionControl& control = {});

/// Resumes the compaction of `specimen` with `scene` (both as the run started with) from
/// `from`, a checkpoint taken by that run: the result is the one the run would have had.
/// Throws InputError if the checkpoint does not belong to this specimen.
CompactionResult resumeCompaction(const ParticleSet& specimen, const Scene& scene,
                                  const CompactionCheckpoint& from,
                                  const CompactionControl& control = {});

}  // namespace soilfabric::oedometer
