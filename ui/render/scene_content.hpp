#pragma once
/// \file
/// What a picture of a Frame contains, computed without VTK: which particles are drawn and
/// in which colour, the legend's scale, and the force-chain segments with their thickness.
/// The VTK scene (fabric_scene.hpp) only copies these into its arrays, and tests check
/// them directly.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "colour_maps.hpp"
#include "model/frame.hpp"
#include "render_options.hpp"

namespace soilfabric::render {

/// The colour scale of one layer, for its legend.
struct ColourLegend {
  std::string title;  ///< With the unit, e.g. "normal force (N)".
  double min = 0.0, max = 1.0;
  const ColourMap* map = nullptr;  ///< Continuous scale; null for categories.
  /// Named colours instead of a scale (PF/LP).
  std::vector<std::pair<std::string, Rgb>> categories;
};

/// Ids of the particles drawn under `options` (clip or slab, hidden LP), in id order.
std::vector<std::int32_t> visibleParticles(const Frame& frame, const RenderOptions& options);

/// Colouring by interval shows one named swatch per interval up to this many intervals.
inline constexpr int kMaxIntervalSwatches = 30;

/// The legend of the particle colouring of `frame`.
ColourLegend particleLegend(const Frame& frame, const RenderOptions& options);

/// RGB bytes (3 per id) of the particles `ids`, per `options` and `legend`.
std::vector<std::uint8_t> particleColours(const Frame& frame, const std::vector<std::int32_t>& ids,
                                          const RenderOptions& options, const ColourLegend& legend);

/// Contacts with fn > 0 per particle, walls included (-).
std::vector<double> contactCounts(const Frame& frame);
/// Sum of the normal forces on each particle (N).
std::vector<double> normalForceSums(const Frame& frame);

/// One force-chain segment: particle centre to particle centre, or to the contact point
/// on a wall.
struct ChainSegment {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  ///< m
  double fn = 0.0;                              ///< Normal force (N).
};

struct ForceChains {
  std::vector<ChainSegment> segments;
  double mean_force = 0.0;  ///< Mean fn over all contacts with fn > 0 (N).
  double threshold = 0.0;   ///< Drawn: fn > threshold (N).
  double max_force = 0.0;   ///< Largest fn drawn (N); sets the scales.
  double max_radius = 0.0;  ///< Drawn radius of the strongest chain (m).
};

/// The force chains of `frame`: contacts above the threshold whose particles are inside
/// the clip (hidden loose particles still carry their chains). The strongest chain is
/// drawn with radius options.chain_radius_factor x the median radius of the particles
/// the chains join.
ForceChains forceChains(const Frame& frame, const RenderOptions& options);

/// Drawn radius of a chain carrying `fn` (m): proportional to fn / max_force, at least
/// kMinChainRadiusFraction of the maximum so weak chains stay visible.
double chainRadius(double fn, const ForceChains& chains);
inline constexpr double kMinChainRadiusFraction = 0.15;

/// Chain colour on forceMap(): linear from the threshold (t = 0) to max_force (t = 1).
Rgb chainColour(double fn, const ForceChains& chains);

}  // namespace soilfabric::render

namespace soilfabric::render {

/// An axis-aligned box (m).
struct Bounds {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double diagonal() const { return (hi - lo).norm(); }
};

/// The box holding every particle (spheres, not centres) and every wall quad's corners;
/// a unit box around the origin for an empty frame.
Bounds frameBounds(const Frame& frame);

/// A wall drawn as a rectangle: four corners in order around it (m).
struct WallQuad {
  std::array<Vec3, 4> corners;
  /// Whether each edge (corner k to k + 1) belongs to the wall's outline.
  std::array<bool, 4> outlined{true, true, true, true};
};

/// The walls of `frame` as rectangles. Axis-aligned walls span the cell the opposing walls
/// bound (the particles' extent where a side has no wall); others a square of the
/// particles' diagonal around the point nearest the particles' centre. A cylinder wall
/// is 48 facets around its axis over the cell's extent along it, and the planes across
/// its axis (base and top) are discs of 48 wedges.
std::vector<WallQuad> wallQuads(const Frame& frame);

}  // namespace soilfabric::render

namespace soilfabric::render {

/// The drawn particle first hit by the ray from `origin` along `direction` (m; direction
/// need not be unit), among `ids` drawn at `scale` x their radius; nullopt if none is hit.
std::optional<std::int32_t> pickParticle(const Frame& frame, const std::vector<std::int32_t>& ids,
                                         double scale, const Vec3& origin, const Vec3& direction);

}  // namespace soilfabric::render
