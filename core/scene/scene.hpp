#pragma once
/// \file
/// The scene: everything one study needs, as read from a scene file
/// (shared/design/interfaces.md, docs/scene-file.md). SI units throughout; grading-curve
/// diameters are the one exception, given in mm as sieve data usually is.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/container.hpp"
#include "gsd/grading_curve.hpp"

namespace soilfabric {

/// Scene file format tag this version reads and writes.
inline constexpr const char* kSceneFormat = "soilfabric-scene/1";

using Triple = std::array<double, 3>;

/// "gsd": the grading curve and how finely to split it.
struct GsdSection {
  std::vector<GradingPoint> points;  ///< Diameter in m (mm in the file), percent 0..100.
  int intervals = 20;                ///< Number of equal-mass intervals (-).
  bool operator==(const GsdSection&) const = default;
};

enum class Arrangement { LayerWise, Discrete };
enum class PackingFill { Complete, Original };

/// "specimen": the container and what fills it.
struct SpecimenSection {
  Container container = Container::box(Vec3(0.02, 0.02, 0.02));
  double porosity = 0.35;   ///< Target porosity n (-).
  double density = 2650.0;  ///< Grain density rho_s (kg/m^3).
  Arrangement arrangement = Arrangement::LayerWise;
  PackingFill fill = PackingFill::Complete;
  std::uint64_t seed = 1;  ///< Random seed of the packing.
  /// Complete fill: a grown column taller than the container is densified to its height
  /// by a short frictionless DEM relaxation (docs/packing.md); false keeps it as grown.
  bool densify = true;
  bool operator==(const SpecimenSection&) const = default;
};

/// One explicit particle of "particles".
struct ParticleSpec {
  Triple x{0, 0, 0};        ///< Centre (m).
  double radius = 0.001;    ///< Radius (m).
  double density = 2650.0;  ///< Density (kg/m^3).
  Triple v{0, 0, 0};        ///< Velocity (m/s).
  Triple w{0, 0, 0};        ///< Angular velocity (rad/s).
  bool fixed = false;       ///< Fixed particles never move.
  bool operator==(const ParticleSpec&) const = default;
};

/// One plane wall of "walls": particles live on the side the normal points to.
struct WallSpec {
  Triple point{0, 0, 0};   ///< A point on the plane (m).
  Triple normal{0, 0, 1};  ///< Unit normal (-), normalised on reading.
  Triple v{0, 0, 0};       ///< Velocity of the wall (m/s).
  bool operator==(const WallSpec&) const = default;
};

/// Contact parameters for particle-wall contacts; unset members take the particle value.
struct WallContactSection {
  std::optional<double> kn, kt, gn, gt, mu, restitution;
  bool operator==(const WallContactSection&) const = default;
};

/// "contact": the linear contact law of the method.
struct ContactSection {
  double kn = 2.0e7;                  ///< Normal stiffness (N/m).
  double kt = 2.0e7;                  ///< Tangential stiffness (N/m).
  double gn = 1.6e4;                  ///< Normal viscous damping per effective mass (1/s).
  double gt = 0.8e4;                  ///< Tangential viscous damping per effective mass (1/s).
  std::optional<double> restitution;  ///< Collision restitution; replaces gn when set (-).
  bool tension = false;               ///< Whether the damped normal force may pull.
  double mu = 0.5;                    ///< Coulomb friction coefficient (-).
  double beta = 0.12;                 ///< Rolling stiffness factor, Kr = beta Kt (-).
  double eta = 1.0;                   ///< Rolling moment cap factor, eta mu |Fn| R (-).
  WallContactSection wall;
  bool operator==(const ContactSection&) const = default;
};

/// "time": step, duration and output cadence.
struct TimeSection {
  std::optional<double> dt;           ///< Time step (s); nullopt is "auto".
  double dt_safety = 0.1;             ///< Auto step as a fraction of sqrt(m_min / k_max) (-).
  double t_end = 0.012;               ///< Duration (s); ignored when steps is set.
  std::optional<std::int64_t> steps;  ///< Duration as a number of steps instead of t_end.
  double output_every = 3.2e-4;       ///< Interval between time-series samples (s).
  /// Interval between the frames a result file keeps (s), rounded to a whole number of
  /// output intervals; 0 keeps none. The first and the final state are always kept.
  double frame_every = 3.2e-4;
  bool dt_check_warn = false;  ///< false: a step above the stable limit is an error.
  bool operator==(const TimeSection&) const = default;
};

enum class PistonMode { Stress, Velocity };

/// How a stress stage is applied (docs/analysis.md, "Quasi-static loading").
enum class Loading {
  Dynamic,      ///< The servo drives the piston from the start, with the scene's law alone.
  QuasiStatic,  ///< FIRE brings grains and piston to equilibrium at the stage's load first.
};

/// "oedometer": how the piston (the top wall) loads the specimen in the rigid cell.
struct OedometerSection {
  PistonMode mode = PistonMode::Stress;
  double stress = 1.0e5;  ///< Target vertical stress (Pa); the single stage without `stages`.
  /// Staged loading: vertical stresses applied in turn (Pa); empty means {stress}.
  std::vector<double> stages;
  std::optional<double> velocity;  ///< Piston speed in velocity mode (m/s, > 0 compresses).
  double tolerance = 0.01;         ///< Stress held when within this fraction of the target (-).
  double servo_gain = 0.5;         ///< Fraction of the load error the servo corrects per step (-).
  double max_velocity = 0.2;       ///< Speed limit of the servo-driven piston (m/s).
  /// Stress mode only: quasi-static loading minimises each stage onto its load with FIRE
  /// before the servo takes over; the end criterion is the same.
  Loading loading = Loading::Dynamic;
  /// The stress levels in order: `stages`, or `stress` alone.
  std::vector<double> stressLevels() const {
    return stages.empty() ? std::vector<double>{stress} : stages;
  }
  bool operator==(const OedometerSection&) const = default;
};

/// "stop": when a run has settled.
struct StopSection {
  double kinetic_energy = 1.0e-7;  ///< Kinetic energy below which the run stops (J).
  /// And static equilibrium: the unbalanced force ratio (mean net force on touching
  /// particles over the mean normal force) below this (-). Without it a specimen that
  /// starts at rest would count as settled before the load has crossed it. null: the
  /// kinetic energy alone decides.
  std::optional<double> unbalanced_force = 0.01;
  bool operator==(const StopSection&) const = default;
};

/// "fabric": the primary-fabric criterion.
struct FabricSection {
  int min_contacts = 4;                      ///< Load-carrying contacts for PF (-).
  double force_threshold = 1e-12;            ///< Absolute normal-force threshold (N).
  std::optional<double> relative_threshold;  ///< Threshold as a multiple of the mean (-).
  bool operator==(const FabricSection&) const = default;
};

/// The grading curve of the default scene (0.6-3 mm sand, 20 intervals).
GsdSection defaultGsd();

/// A whole scene. Default-constructed, it is the documented default scene.
struct Scene {
  GsdSection gsd = defaultGsd();  ///< Used when the scene generates particles (pack).
  SpecimenSection specimen;
  std::vector<ParticleSpec> particles;
  std::optional<std::vector<WallSpec>> walls;
  ContactSection contact;
  Triple gravity{0, 0, 0};  ///< Gravitational acceleration (m/s^2).
  TimeSection time;
  std::optional<OedometerSection> oedometer;
  StopSection stop;
  FabricSection fabric;
  bool operator==(const Scene&) const = default;
};

const char* arrangementName(Arrangement a);  ///< "layer-wise" or "discrete".
const char* fillName(PackingFill f);         ///< "complete" or "original".
const char* pistonModeName(PistonMode m);    ///< "stress" or "velocity".
const char* loadingName(Loading l);          ///< "dynamic" or "quasi-static".
/// Throws InputError (naming oedometer.loading) for quasi-static loading in velocity mode.
void checkLoading(const OedometerSection& o);

}  // namespace soilfabric
