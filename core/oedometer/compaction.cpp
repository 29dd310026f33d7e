#include "oedometer/compaction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "common/error.hpp"
#include "common/log_progress.hpp"
#include "common/number_format.hpp"
#include "dem/container_walls.hpp"
#include "dem/equilibrium.hpp"
#include "dem/scene_settings.hpp"
#include "dem/time_step.hpp"

namespace soilfabric::oedometer {

namespace {

// Settling is checked every kSettlingCheckEvery steps: often enough that a settled run
// stops within a fraction of an output interval, rarely enough that the O(N) check is
// cheap. kSettledChecks in a row, so a passing instant of calm does not end a stage.
constexpr std::int64_t kCheckEvery = kSettlingCheckEvery;
// The cancel flag is polled this often (steps): a stop from the GUI takes effect within a
// few tens of milliseconds even for large specimens.
constexpr std::int64_t kCancelEvery = 50;
// Quasi-static loading ends at this unbalanced force ratio with the piston's load within
// this fraction of the stage's: the densification's equilibrium (packing/column_densification).
constexpr double kQuasiStaticRatio = 0.01;
// Its minimisation damps collisions to this restitution: with the method's damping
// (restitution about 0.999 for fine grains) grains the piston knocks loose fly on, and a
// loose specimen turned into a gas that FIRE could not stop (docs/analysis.md).
constexpr double kQuasiStaticRestitution = 0.25;
// FIRE's step may grow to this fraction of the stable limit sqrt(2 m_min / k), about
// 0.28 sqrt(m_min / k): the densification's 0.3 (packing/column_densification.cpp).
constexpr double kQuasiStaticMaxStep = 0.2;
// The minimisation's piston speed: the speed at which a collision presses the lightest
// grain by this fraction of its diameter (v = f d sqrt(k / m)); the servo's speed limit
// if that is higher (6.3 m/s for NG Cu 2.5). Only the end state counts. At the servo's
// 0.2 m/s and a fixed step, the loose NG Cu 2.5 specimen had closed 87 um of its 128 um
// after 85,000 steps; at 6.3 m/s with the grown step, all of it in 67,850.
constexpr double kQuasiStaticPress = 1e-3;
// While a quasi-static stage settles under the scene's own dynamics, a kinetic energy
// above this multiple of the stop limit means the minimised specimen is collapsing
// (a loose arch giving way): it is minimised again under the stage's load.
constexpr double kCollapseEnergy = 10.0;

// How far a run is, for progress bars and ETAs: the larger of the time limit's share used
// and the stages' way to settling. Within a stage whose stress is held, the slower of the
// kinetic energy's way down from the stage's peak to its limit and the unbalanced force
// ratio's way down from 1 to its limit, both on log scales. It never goes back. (By time
// alone, the default scene showed 1 % and an ETA of 25 minutes when it settled.)
class ProgressEstimate {
  static constexpr double kShownBeforeTheEnd = 0.99;

 public:
  ProgressEstimate(int stages, double kinetic_limit, std::optional<double> ratio_limit)
      : stages_(stages), kinetic_limit_(kinetic_limit), ratio_limit_(ratio_limit) {}

  void startStage() { peak_kinetic_ = 0.0; }

  double update(double time_fraction, int stage, bool stress_held, double kinetic, double ratio) {
    peak_kinetic_ = std::max(peak_kinetic_, kinetic);
    double within = 0.0;
    if (stress_held) {
      within = logProgress(kinetic, peak_kinetic_, kinetic_limit_);
      if (ratio_limit_) within = std::min(within, logProgress(ratio, 1.0, *ratio_limit_));
    }
    shown_ = std::max({shown_, time_fraction, (stage + within) / stages_});
    // Only the end shows 100 %: a settled-looking state may still ring for a while (the
    // quasi-static confirmation), and "100 %, ETA 0 s" for minutes misleads.
    return std::min(shown_, kShownBeforeTheEnd);
  }

 private:
  int stages_;
  double kinetic_limit_;
  std::optional<double> ratio_limit_;
  double peak_kinetic_ = 0.0;
  double shown_ = 0.0;
};

// The cell's geometry and the measures taken from it.
class Cell {
 public:
  Cell(const ParticleSet& specimen, const Container& container)
      : bounds_(dem::cellBounds(specimen, container)) {
    for (std::size_t i = 0; i < specimen.size(); ++i) {
      solid_volume_ += 4.0 / 3.0 * std::numbers::pi * std::pow(specimen.radius[i], 3);
    }
    height0_ = bounds_.hi.z() - bounds_.lo.z();
    wall_count_ = walls().size();
  }

  std::vector<dem::Wall> walls() const { return dem::cellWalls(bounds_); }
  std::size_t base() const { return dem::baseWallIndex(wall_count_); }
  std::size_t piston() const { return dem::topWallIndex(wall_count_); }
  double pistonArea() const { return bounds_.area(); }
  double height(const dem::Simulation& sim) const {
    return sim.walls()[piston()].point.z() - sim.walls()[base()].point.z();
  }
  double initialHeight() const { return height0_; }
  // Loaded area of wall w now (m^2): side walls shrink with the specimen.
  double area(const dem::Simulation& sim, std::size_t w) const {
    if (w == base() || w == piston()) return pistonArea();
    if (cylinder()) return 2.0 * std::numbers::pi * bounds_.radius * height(sim);
    const double width = w < 2 ? bounds_.hi.y() - bounds_.lo.y() : bounds_.hi.x() - bounds_.lo.x();
    return width * height(sim);
  }
  double stress(const dem::Simulation& sim, std::size_t w) const {
    return sim.wallLoad(w) / area(sim, w);
  }
  // Mean over the lateral walls (each side of a box, or the cylinder's one).
  double lateralStress(const dem::Simulation& sim) const {
    const std::size_t lateral = base();
    double sum = 0.0;
    for (std::size_t w = 0; w < lateral; ++w) sum += stress(sim, w);
    return sum / static_cast<double>(lateral);
  }
  double porosity(const dem::Simulation& sim) const {
    return 1.0 - solid_volume_ / (pistonArea() * height(sim));
  }

 private:
  bool cylinder() const { return bounds_.radius > 0.0; }
  dem::CellBounds bounds_;
  std::size_t wall_count_ = 0;
  double height0_ = 0.0;
  double solid_volume_ = 0.0;
};

void appendSample(TimeSeries& s, const dem::Simulation& sim, const Cell& cell, int stage,
                  std::size_t particles) {
  s.time.push_back(sim.time());
  s.kinetic_energy.push_back(sim.kineticEnergy());
  s.elastic_energy.push_back(sim.elasticEnergy());
  const double piston = cell.stress(sim, cell.piston()), base = cell.stress(sim, cell.base());
  const double lateral = cell.lateralStress(sim);
  const double vertical = 0.5 * (piston + base);
  s.piston_stress.push_back(piston);
  s.base_stress.push_back(base);
  s.lateral_stress.push_back(lateral);
  s.k0.push_back(vertical > 0.0 ? lateral / vertical : 0.0);
  s.vertical_strain.push_back((cell.initialHeight() - cell.height(sim)) / cell.initialHeight());
  s.porosity.push_back(cell.porosity(sim));
  std::size_t ends = 2 * sim.particleContactCount();
  s.wall_count = sim.walls().size();
  for (std::size_t w = 0; w < s.wall_count; ++w) {
    ends += static_cast<std::size_t>(sim.wallContactCount(w));
    s.wall_load.push_back(sim.wallLoad(w));
  }
  s.coordination_number.push_back(static_cast<double>(ends) / static_cast<double>(particles));
  s.unbalanced_force.push_back(sim.unbalancedForceRatio());
  s.stage.push_back(stage);
}

// A checkpoint of another specimen (or a damaged one) would resume into nonsense.
void checkBelongs(const CompactionCheckpoint& from, const ParticleSet& specimen) {
  const ParticleSet& p = from.simulation.particles;
  bool same = p.size() == specimen.size() && from.simulation.id_of.size() == p.size();
  for (std::size_t i = 0; same && i < p.size(); ++i) {
    const std::int32_t id = from.simulation.id_of[i];
    same = id >= 0 && static_cast<std::size_t>(id) < specimen.size() &&
           p.radius[i] == specimen.radius[static_cast<std::size_t>(id)] &&
           p.density[i] == specimen.density[static_cast<std::size_t>(id)];
  }
  if (!same) {
    throw InputError::field("checkpoint", std::to_string(p.size()) + " particles",
                            "must be of the specimen being compacted (" +
                                std::to_string(specimen.size()) +
                                " particles, the same sizes and densities)");
  }
}

}  // namespace

const char* compactionEndName(CompactionEnd end) {
  switch (end) {
    case CompactionEnd::Settled:
      return "settled";
    case CompactionEnd::TimeLimit:
      return "time-limit";
    case CompactionEnd::Cancelled:
      return "cancelled";
  }
  return "?";
}

namespace {

// compact() from the start (from == nullptr) or from a checkpoint of the same run.
CompactionResult runCompaction(const ParticleSet& specimen, const Scene& scene,
                               const CompactionControl& control, const CompactionCheckpoint* from) {
  if (specimen.size() == 0) {
    throw InputError::field("specimen", "0 particles", "needs at least one particle to compact");
  }
  const OedometerSection o = scene.oedometer.value_or(OedometerSection{});
  if (o.mode == PistonMode::Velocity && !o.velocity) {
    throw InputError::field("oedometer.velocity", "null", "is required in velocity mode");
  }
  checkLoading(o);
  const Cell cell(specimen, scene.specimen.container);
  const dem::TimeStepChoice step =
      dem::chooseTimeStep(specimen, scene.time, dem::stiffest(scene.contact));
  const dem::RunLength length = dem::runLength(scene.time, step.dt);
  // The time limit (s): t_end, or time.steps at the scene's step. It is kept in time, not
  // only in steps: a quasi-static minimisation takes longer steps than the scene's (a
  // loose specimen's run had gone on to 1.15 t_end). The margin absorbs the rounding of
  // the summed steps, so a dynamic run still ends on its last step.
  const double time_limit = static_cast<double>(length.steps) * step.dt;
  const auto timeLeft = [&](const dem::Simulation& s) {
    return time_limit * (1.0 - 1e-9) - s.time();
  };
  // The share of the limit used, in steps or in time, whichever is further.
  const auto limitUsed = [&](const dem::Simulation& s) {
    return std::max(static_cast<double>(s.stepCount()) /
                        static_cast<double>(std::max<std::int64_t>(length.steps, 1)),
                    s.time() / time_limit);
  };
  const dem::SimulationSettings settings = dem::simulationSettings(scene, step.dt);
  if (from != nullptr) {
    checkBelongs(*from, specimen);
    if (from->simulation.walls.size() != cell.walls().size()) {
      throw InputError::field(
          "checkpoint", std::to_string(from->simulation.walls.size()) + " walls",
          "must be of the scene's cell (" + std::to_string(cell.walls().size()) + " walls)");
    }
  }
  const std::unique_ptr<dem::Simulation> simulation =
      from != nullptr ? std::make_unique<dem::Simulation>(from->simulation, settings)
                      : std::make_unique<dem::Simulation>(specimen, cell.walls(), settings);
  dem::Simulation& sim = *simulation;

  const std::vector<double> levels = o.stressLevels();
  int stage = from != nullptr ? from->stage : 0;
  bool holding = from != nullptr && from->holding;  // velocity mode: target reached, piston stopped
  ProgressEstimate estimate(static_cast<int>(levels.size()), scene.stop.kinetic_energy,
                            scene.stop.unbalanced_force);
  CompactionResult result;
  auto last_progress = std::chrono::steady_clock::now();
  const auto reportProgress = [&](double done, double target, double ratio) {
    if (control.progress) {
      control.progress({done, sim.time(), time_limit, stage, static_cast<int>(levels.size()),
                        cell.stress(sim, cell.piston()), target, sim.kineticEnergy(),
                        (cell.initialHeight() - cell.height(sim)) / cell.initialHeight(), ratio});
    }
    if (control.live) control.live(sim);
  };
  // Quasi-static loading: FIRE moves the grains and the piston, a free wall pressed with
  // the stage's load and as heavy as the specimen, as one minimisation until they carry
  // that load in static equilibrium (the densification's criterion); the servo then
  // holds it while the scene's own dynamics settle. Returns false if cancelled.
  double specimen_mass = 0.0;  // the quasi-static piston's inertia
  double press_speed = o.max_velocity;
  if (o.loading == Loading::QuasiStatic) {
    double d_lightest = 0.0, m_lightest = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < specimen.size(); ++i) {
      const double m = specimen.mass(i);
      specimen_mass += m;
      if (m < m_lightest) {
        m_lightest = m;
        d_lightest = 2.0 * specimen.radius[i];
      }
    }
    // sqrt(m / k) of the lightest grain is stable_limit / sqrt(2).
    press_speed = std::max(
        press_speed, kQuasiStaticPress * d_lightest * std::numbers::sqrt2 / step.stable_limit);
  }
  const auto loadQuasiStatically = [&](double target) {
    dem::EquilibriumTarget minimise;
    minimise.unbalanced_force = kQuasiStaticRatio;
    minimise.cancel = control.cancel;
    minimise.restitution = kQuasiStaticRestitution;
    minimise.max_dt = kQuasiStaticMaxStep * step.stable_limit;
    // No step of FIRE is longer than max_dt, so this many cannot pass the time limit.
    minimise.max_steps = std::max<std::int64_t>(
        0, std::min<std::int64_t>(length.steps - sim.stepCount(),
                                  static_cast<std::int64_t>(timeLeft(sim) / minimise.max_dt)));
    minimise.piston =
        dem::Piston{cell.piston(), target * cell.pistonArea(), specimen_mass, press_speed};
    minimise.on_check = [&](const dem::Simulation& now, double ratio) {
      const auto wall_now = std::chrono::steady_clock::now();
      if (wall_now - last_progress < control.progress_every) return;
      last_progress = wall_now;
      const double piston = cell.stress(now, cell.piston());
      reportProgress(
          estimate.update(limitUsed(now), stage, std::abs(piston - target) <= o.tolerance * target,
                          now.kineticEnergy(), ratio),
          target, ratio);
    };
    const dem::EquilibriumResult loaded = dem::relaxToEquilibrium(sim, minimise);
    if (!loaded.status.ok) throw Error("compaction stopped: " + loaded.status.message);
    result.quasi_static_steps += loaded.steps;
    ++result.quasi_static_minimisations;
    return !loaded.cancelled;
  };
  const auto startStage = [&] {
    holding = false;
    estimate.startStage();
    const Vec3 inward = sim.walls()[cell.piston()].normal;
    if (o.mode == PistonMode::Stress) {
      const double target = levels[static_cast<std::size_t>(stage)];
      if (o.loading == Loading::QuasiStatic && !loadQuasiStatically(target)) return false;
      sim.setWallServo(cell.piston(), {target * cell.pistonArea(), o.servo_gain, o.max_velocity});
    } else {
      sim.setWallVelocity(cell.piston(), *o.velocity * inward);
    }
    return true;
  };
  result.dt = step.dt;
  result.dt_automatic = step.automatic;
  result.stable_limit = step.stable_limit;
  FrameRecorder frames =
      from != nullptr ? FrameRecorder(from->frames, from->outputs_per_frame, kFrameMemoryBudget)
                      : FrameRecorder(scene.time.frame_every, scene.time.output_every);
  const auto sampleNow = [&] {
    appendSample(result.series, sim, cell, stage, specimen.size());
    if (frames.dueAt(static_cast<std::int64_t>(result.series.time.size()) - 1))
      frames.add(recordFrame(sim.time(), sim.state(), sim.contacts()));
    if (control.output) control.output(sim);
  };
  std::int64_t next_output = from != nullptr ? from->next_output : length.output_every;
  bool ended = false;
  int settled_checks = from != nullptr ? from->settled_checks : 0;
  std::int64_t next_check = from != nullptr ? from->next_check : kCheckEvery;
  const auto cancelled = [&] {
    result.end = CompactionEnd::Cancelled;
    result.end_reason = "cancelled at t = " + formatShort(sim.time()) + " s";
    ended = true;
  };
  // A stage begun: after a quasi-static loading, a sample of its end, and the output and
  // check schedule carried on from where the minimisation stopped.
  std::int64_t minimised_at = from != nullptr ? from->minimised_at : 0;
  const auto beginStage = [&] {
    const std::int64_t before = sim.stepCount();
    if (!startStage()) {
      cancelled();
      return;
    }
    minimised_at = sim.stepCount();
    if (sim.stepCount() == before) return;
    sampleNow();
    const std::int64_t every = length.output_every;
    next_output = (sim.stepCount() / every + 1) * every;
    next_check = sim.stepCount() + kCheckEvery;
  };
  // At a check, when the caller wants one (also after a new minimisation: a run that
  // minimises at every check must be resumable too).
  const auto checkpointIfDue = [&] {
    if (ended || !control.checkpoint || !control.checkpoint_due || !control.checkpoint_due())
      return;
    control.checkpoint({sim.checkpoint(), stage, holding, settled_checks, next_output, next_check,
                        minimised_at, result.quasi_static_steps, result.quasi_static_minimisations,
                        result.series, frames.frames, frames.outputs_per_frame});
  };
  if (from == nullptr) {
    sampleNow();
    beginStage();
  } else {
    result.series = from->series;
    result.quasi_static_steps = from->quasi_static_steps;
    result.quasi_static_minimisations = from->quasi_static_minimisations;
  }

  while (!ended && sim.stepCount() < length.steps && timeLeft(sim) > 0.0) {
    const std::int64_t chunk = std::min(
        {kCancelEvery, length.steps - sim.stepCount(), next_output - sim.stepCount(),
         next_check - sim.stepCount(),
         std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(timeLeft(sim) / step.dt)))});
    const dem::StepStatus status = sim.step(chunk);
    if (!status.ok) throw Error("compaction stopped: " + status.message);
    if (sim.stepCount() == next_output) {
      sampleNow();
      next_output += length.output_every;
    }
    if (control.cancel != nullptr && control.cancel->load()) {
      cancelled();
      break;
    }
    // Settling checks (and the piston of velocity mode) every kCheckEvery steps.
    const bool at_check = sim.stepCount() >= next_check || sim.stepCount() == length.steps;
    if (!at_check) continue;
    next_check = sim.stepCount() + kCheckEvery;
    const double target = levels[static_cast<std::size_t>(stage)];
    const double piston = cell.stress(sim, cell.piston());
    const double kinetic = sim.kineticEnergy();
    const bool calm = kinetic < scene.stop.kinetic_energy;
    const double ratio = scene.stop.unbalanced_force ? sim.unbalancedForceRatio() : 0.0;
    const bool balanced = !scene.stop.unbalanced_force || ratio < *scene.stop.unbalanced_force;
    if (o.mode == PistonMode::Velocity && !holding && piston >= target) {
      sim.setWallVelocity(cell.piston(), Vec3::Zero());
      holding = true;
    }
    const bool stress_held =
        o.mode == PistonMode::Stress ? std::abs(piston - target) <= o.tolerance * target : holding;
    settled_checks = stress_held && calm && balanced ? settled_checks + 1 : 0;
    const bool collapsing = kinetic > kCollapseEnergy * scene.stop.kinetic_energy;
    const bool unconfirmed =
        settled_checks == 0 && sim.stepCount() - minimised_at >= kConfirmChecks * kCheckEvery;
    if (o.loading == Loading::QuasiStatic && (collapsing || unconfirmed)) {
      beginStage();
      if (ended) break;
      checkpointIfDue();
      continue;
    }
    const double done = estimate.update(limitUsed(sim), stage, stress_held, kinetic, ratio);
    if (settled_checks >= kSettledChecks) {
      settled_checks = 0;
      if (static_cast<std::size_t>(stage) + 1 < levels.size()) {
        ++stage;
        beginStage();
        if (ended) break;
      } else {
        result.end = CompactionEnd::Settled;
        result.end_reason =
            "settled at t = " + formatShort(sim.time()) + " s: piston stress " +
            formatShort(piston) + " Pa within " + formatShort(100 * o.tolerance) + " % of " +
            formatShort(target) + " Pa, kinetic energy " + formatShort(kinetic) + " J below " +
            formatShort(scene.stop.kinetic_energy) + " J" +
            (scene.stop.unbalanced_force ? " and unbalanced force ratio " + formatShort(ratio) +
                                               " below " + formatShort(*scene.stop.unbalanced_force)
                                         : std::string());
        ended = true;
      }
    }
    checkpointIfDue();
    const auto now = std::chrono::steady_clock::now();
    if ((control.progress || control.live) &&
        (ended || now - last_progress >= control.progress_every)) {
      last_progress = now;
      reportProgress(ended && result.end == CompactionEnd::Settled ? 1.0 : done, target, ratio);
    }
  }
  if (!ended) {
    result.end = CompactionEnd::TimeLimit;
    result.end_reason = "time limit t = " + formatShort(sim.time()) +
                        " s reached before settling: piston stress " +
                        formatShort(cell.stress(sim, cell.piston())) + " Pa (target " +
                        formatShort(levels[static_cast<std::size_t>(stage)]) + " Pa, stage " +
                        std::to_string(stage + 1) + " of " + std::to_string(levels.size()) +
                        "), kinetic energy " + formatShort(sim.kineticEnergy()) + " J (limit " +
                        formatShort(scene.stop.kinetic_energy) + " J)";
  }
  if (result.quasi_static_steps > 0) {
    result.end_reason +=
        "; " + std::to_string(result.quasi_static_steps) + " of the " +
        std::to_string(sim.stepCount()) + " steps were quasi-static loading, in " +
        std::to_string(result.quasi_static_minimisations) +
        (result.quasi_static_minimisations == 1 ? " minimisation" : " minimisations");
  }
  if (result.series.time.back() != sim.time()) {
    appendSample(result.series, sim, cell, stage, specimen.size());
  }
  result.steps = sim.stepCount();
  sim.releaseListScratch();
  result.particles = sim.state();
  result.contacts = sim.contacts();
  frames.addFinal(sim.time(), result.particles, result.contacts);
  result.frames = std::move(frames.frames);
  for (std::size_t w = 0; w < sim.walls().size(); ++w) {
    const dem::Wall& wall = sim.walls()[w];
    result.walls.push_back(
        {wall.point, wall.normal, wall.velocity, sim.wallLoad(w), cell.area(sim, w), wall.radius});
  }
  return result;
}

}  // namespace

CompactionResult compact(const ParticleSet& specimen, const Scene& scene,
                         const CompactionControl& control) {
  return runCompaction(specimen, scene, control, nullptr);
}

CompactionResult resumeCompaction(const ParticleSet& specimen, const Scene& scene,
                                  const CompactionCheckpoint& from,
                                  const CompactionControl& control) {
  return runCompaction(specimen, scene, control, &from);
}

}  // namespace soilfabric::oedometer
