#pragma once
/// \file
/// What a picture of a Frame shows and from where: particle colouring, loose particles,
/// force chains, walls, legend, axes, clipping and the camera. Shared by the GUI view and
/// the headless snapshot; docs/rendering.md describes every option and its scale.

#include <optional>
#include <string>

#include "common/vec3.hpp"
#include "model/particle_set.hpp"

namespace soilfabric::render {

/// How particles are coloured.
enum class ParticleColouring {
  Interval,      ///< By GSD size interval (0 = coarsest).
  Fabric,        ///< Primary fabric versus loose particles.
  Coordination,  ///< By the number of contacts with fn > 0 (walls included).
  Force,         ///< By the sum of the normal forces on the particle (N).
};

/// How loose particles (LP) are drawn when the frame is classified.
enum class LooseDisplay {
  Show,  ///< Like every other particle.
  Fade,  ///< In a pale version of their colour, so the primary fabric stands out.
  Hide,  ///< Not drawn at all.
};

/// Which contacts are drawn as force chains: normal force above a threshold.
struct ChainThreshold {
  enum class Kind { RelativeToMean, Absolute };
  Kind kind = Kind::RelativeToMean;
  /// Multiple of the mean normal force of contacts with fn > 0 (RelativeToMean, -), or
  /// a force (Absolute, N). The default shows the forces above the mean.
  double value = 1.0;
};

/// Cutting the specimen open to see inside. Applied to particle centres.
struct ClipSettings {
  enum class Mode {
    None,
    HalfSpace,  ///< Keeps particles whose centre coordinate along `axis` is <= position.
    Slab,       ///< Keeps particles whose centre lies within width/2 of position.
  };
  Mode mode = Mode::None;
  int axis = 1;           ///< 0 = x, 1 = y, 2 = z.
  double position = 0.0;  ///< Plane or slab centre along `axis` (m).
  double width = 0.0;     ///< Slab thickness (m), > 0 for a slab.
};

enum class CameraPreset { Iso, Front, Side, Top };

/// The camera: a preset looking at the specimen's bounding box, or explicit vectors.
struct CameraSettings {
  CameraPreset preset = CameraPreset::Iso;
  std::optional<Vec3> position;     ///< Eye position (m); overrides the preset.
  std::optional<Vec3> focal_point;  ///< Point looked at (m); default the specimen centre.
  std::optional<Vec3> view_up;      ///< Up direction (-); default +z (+y for Top).
  double zoom = 1.0;                ///< > 1 magnifies (-).
};

enum class WallDisplay { Outline, Planes, Off };

struct RenderOptions {
  ParticleColouring colouring = ParticleColouring::Fabric;
  LooseDisplay loose = LooseDisplay::Show;
  bool chains = true;  ///< Draw force chains (when the frame has contacts).
  ChainThreshold chain_threshold;
  /// Radius of the strongest chain as a fraction of the median particle radius (-).
  double chain_radius_factor = 0.35;
  /// Spheres are drawn at this fraction of their radius (-); unset: 1, or 0.6 when
  /// chains are drawn, so that the chains between centres show through.
  std::optional<double> particle_scale;
  WallDisplay walls = WallDisplay::Outline;
  bool legend = true;  ///< Colour bars with units.
  bool axes = true;    ///< An x-y-z triad in the corner.
  ClipSettings clip;
  CameraSettings camera;
  /// When set, particles of other intervals (0 = coarsest) are faded, and with
  /// `highlight_class` also those of the interval in the other class.
  std::optional<int> highlight_interval;
  std::optional<FabricClass> highlight_class;

  /// The particle scale in effect (see particle_scale).
  double effectiveParticleScale() const { return particle_scale.value_or(chains ? 0.6 : 1.0); }
};

/// Names used by the CLI and scene-like settings, and their inverses. The parsers throw
/// InputError naming `field` and the allowed names.
const char* colouringName(ParticleColouring c);  ///< interval|fabric|coordination|force
const char* looseDisplayName(LooseDisplay d);    ///< show|fade|hide
const char* cameraPresetName(CameraPreset p);    ///< iso|front|side|top
const char* wallDisplayName(WallDisplay w);      ///< outline|planes|off
ParticleColouring parseColouring(const std::string& text, const std::string& field);
LooseDisplay parseLooseDisplay(const std::string& text, const std::string& field);
CameraPreset parseCameraPreset(const std::string& text, const std::string& field);
WallDisplay parseWallDisplay(const std::string& text, const std::string& field);
/// "x", "y" or "z" as 0, 1, 2.
int parseAxis(const std::string& text, const std::string& field);

}  // namespace soilfabric::render
