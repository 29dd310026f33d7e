#include "scene_content.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace soilfabric::render {

namespace {

bool insideClip(const Vec3& x, const ClipSettings& clip) {
  const double c = x[clip.axis];
  switch (clip.mode) {
    case ClipSettings::Mode::HalfSpace:
      return c <= clip.position;
    case ClipSettings::Mode::Slab:
      return std::abs(c - clip.position) <= 0.5 * clip.width;
    case ClipSettings::Mode::None:
      break;
  }
  return true;
}

bool classified(const Frame& frame) {
  return std::any_of(frame.particles.fabric.begin(), frame.particles.fabric.end(),
                     [](FabricClass c) { return c != FabricClass::Unknown; });
}

int intervalCount(const Frame& frame) {
  int n = static_cast<int>(frame.interval_diameters.size());
  for (std::int32_t i : frame.particles.interval) n = std::max(n, i + 1);
  return n;
}

double maxOf(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

std::string format(const char* pattern, double a, double b) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

std::vector<std::int32_t> visibleParticles(const Frame& frame, const RenderOptions& options) {
  std::vector<std::int32_t> ids;
  const ParticleSet& p = frame.particles;
  const bool hide_loose = options.loose == LooseDisplay::Hide;
  ids.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (hide_loose && p.fabric[i] == FabricClass::LooseParticle) continue;
    if (!insideClip(p.position[i], options.clip)) continue;
    ids.push_back(static_cast<std::int32_t>(i));
  }
  return ids;
}

std::vector<double> contactCounts(const Frame& frame) {
  std::vector<double> count(frame.particles.size(), 0.0);
  for (const ContactRow& c : frame.contacts) {
    if (c.fn <= 0.0) continue;
    count[static_cast<std::size_t>(c.a)] += 1.0;
    if (c.b >= 0) count[static_cast<std::size_t>(c.b)] += 1.0;
  }
  return count;
}

std::vector<double> normalForceSums(const Frame& frame) {
  std::vector<double> sum(frame.particles.size(), 0.0);
  for (const ContactRow& c : frame.contacts) {
    if (c.fn <= 0.0) continue;
    sum[static_cast<std::size_t>(c.a)] += c.fn;
    if (c.b >= 0) sum[static_cast<std::size_t>(c.b)] += c.fn;
  }
  return sum;
}

ColourLegend particleLegend(const Frame& frame, const RenderOptions& options) {
  ColourLegend legend;
  switch (options.colouring) {
    case ParticleColouring::Interval: {
      const int n = intervalCount(frame);
      legend.map = &sizeMap();
      legend.min = 0.0;
      legend.max = std::max(n - 1, 1);
      const bool diameters = static_cast<int>(frame.interval_diameters.size()) == n;
      legend.title = diameters ? "size interval, d (mm)" : "size interval, 0 = coarsest";
      // Up to kMaxIntervalSwatches intervals get a swatch each; more get a scale.
      if (n <= kMaxIntervalSwatches) {
        for (int i = 0; i < n; ++i) {
          const std::string name =
              diameters ? format("%.0f: %.3g mm", i, 1e3 * frame.interval_diameters[i])
                        : std::to_string(i);
          legend.categories.push_back({name, legend.map->at(i / legend.max)});
        }
        legend.map = nullptr;
      }
      break;
    }
    case ParticleColouring::Fabric:
      if (classified(frame)) {
        legend.title = "fabric";
        legend.categories = {{"primary fabric (PF)", kPrimaryFabricColour},
                             {"loose particle (LP)", kLooseColour}};
      } else {
        legend.title = "fabric (not analysed)";
        legend.categories = {{"not analysed", kUnclassifiedColour}};
      }
      break;
    case ParticleColouring::Coordination:
      legend.map = &coordinationMap();
      legend.max = std::max(12.0, maxOf(contactCounts(frame)));
      legend.title = "contacts (-)";
      break;
    case ParticleColouring::Force:
      legend.map = &forceMap();
      legend.max = std::max(maxOf(normalForceSums(frame)), 1e-300);
      legend.title = "particle load (N)";
      break;
  }
  return legend;
}

std::vector<std::uint8_t> particleColours(const Frame& frame, const std::vector<std::int32_t>& ids,
                                          const RenderOptions& options,
                                          const ColourLegend& legend) {
  const ParticleSet& p = frame.particles;
  std::vector<double> value;
  if (options.colouring == ParticleColouring::Coordination) value = contactCounts(frame);
  if (options.colouring == ParticleColouring::Force) value = normalForceSums(frame);
  const bool analysed = classified(frame);
  const double span = legend.max - legend.min;

  std::vector<std::uint8_t> bytes;
  bytes.reserve(3 * ids.size());
  for (std::int32_t id : ids) {
    const std::size_t i = static_cast<std::size_t>(id);
    Rgb c = kUnclassifiedColour;
    switch (options.colouring) {
      case ParticleColouring::Interval:
        if (p.interval[i] >= 0) {
          c = legend.map ? legend.map->at((p.interval[i] - legend.min) / span)
                         : legend.categories[static_cast<std::size_t>(p.interval[i])].second;
        }
        break;
      case ParticleColouring::Fabric:
        if (analysed) {
          c = p.fabric[i] == FabricClass::PrimaryFabric ? kPrimaryFabricColour : kLooseColour;
        }
        break;
      case ParticleColouring::Coordination:
      case ParticleColouring::Force:
        c = legend.map->at((value[i] - legend.min) / span);
        break;
    }
    // Fading keeps the picture opaque (cheap to draw) while letting the PF stand out.
    if (options.loose == LooseDisplay::Fade && p.fabric[i] == FabricClass::LooseParticle)
      c = blend(c, kBackgroundColour, 0.7);
    if (options.highlight_interval &&
        (p.interval[i] != *options.highlight_interval ||
         (options.highlight_class && p.fabric[i] != *options.highlight_class)))
      c = blend(c, kBackgroundColour, 0.85);
    const auto b = toBytes(c);
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  return bytes;
}

ForceChains forceChains(const Frame& frame, const RenderOptions& options) {
  ForceChains chains;
  const ParticleSet& p = frame.particles;
  double sum = 0.0;
  std::size_t positive = 0;
  for (const ContactRow& c : frame.contacts) {
    if (c.fn > 0.0) {
      sum += c.fn;
      ++positive;
    }
  }
  if (positive == 0) return chains;
  chains.mean_force = sum / static_cast<double>(positive);
  chains.threshold = options.chain_threshold.kind == ChainThreshold::Kind::RelativeToMean
                         ? options.chain_threshold.value * chains.mean_force
                         : options.chain_threshold.value;

  for (const ContactRow& c : frame.contacts) {
    if (!(c.fn > chains.threshold)) continue;
    const Vec3& xa = p.position[static_cast<std::size_t>(c.a)];
    if (!insideClip(xa, options.clip)) continue;
    Vec3 to;
    if (c.b >= 0) {
      to = p.position[static_cast<std::size_t>(c.b)];
      if (!insideClip(to, options.clip)) continue;
    } else {
      const std::size_t w = static_cast<std::size_t>(-c.b - 1);
      if (w >= frame.walls.size()) continue;
      const WallState& wall = frame.walls[w];
      to = wall.nearestPoint(xa);  // the contact point on the wall
    }
    chains.segments.push_back({xa, to, c.fn});
    chains.max_force = std::max(chains.max_force, c.fn);
  }

  // The chains' scale is set by the grains that carry them, not by the (many) fines.
  std::vector<double> radii;
  for (const ContactRow& c : frame.contacts) {
    if (!(c.fn > chains.threshold)) continue;
    radii.push_back(p.radius[static_cast<std::size_t>(c.a)]);
    if (c.b >= 0) radii.push_back(p.radius[static_cast<std::size_t>(c.b)]);
  }
  if (!radii.empty()) {
    std::nth_element(radii.begin(), radii.begin() + static_cast<long>(radii.size() / 2),
                     radii.end());
    chains.max_radius = options.chain_radius_factor * radii[radii.size() / 2];
  }
  return chains;
}

double chainRadius(double fn, const ForceChains& chains) {
  if (!(chains.max_force > 0.0)) return 0.0;
  return chains.max_radius * std::max(fn / chains.max_force, kMinChainRadiusFraction);
}

Rgb chainColour(double fn, const ForceChains& chains) {
  const double span = chains.max_force - chains.threshold;
  return forceMap().at(span > 0.0 ? (fn - chains.threshold) / span : 1.0);
}

}  // namespace soilfabric::render

namespace soilfabric::render {

namespace {

Bounds particleBounds(const Frame& frame) {
  const ParticleSet& p = frame.particles;
  if (p.empty()) return {Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  Bounds b{Vec3::Constant(std::numeric_limits<double>::max()),
           Vec3::Constant(std::numeric_limits<double>::lowest())};
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.lo = b.lo.cwiseMin(p.position[i] - Vec3::Constant(p.radius[i]));
    b.hi = b.hi.cwiseMax(p.position[i] + Vec3::Constant(p.radius[i]));
  }
  return b;
}

// The axis of a wall whose normal is within about 0.06 degrees of a coordinate axis, or -1.
int alignedAxis(const Vec3& normal) {
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(std::abs(normal[axis]) - 1.0) < 1e-6) return axis;
  return -1;
}

// A cylinder wall as kCylinderFacets flat facets around its axis, over the cell's extent
// along the axis (its base and top when they are walls). Outlined by its two end rings
// and every fourth seam, so the view stays readable.
void appendCylinderFacets(const WallState& w, const Bounds& cell, std::vector<WallQuad>& quads) {
  constexpr int kCylinderFacets = 48;
  const Vec3 axis = w.normal.normalized();
  const Vec3 a = axis.unitOrthogonal(), b = axis.cross(a);
  // The cell's extent along the axis, from the corners of its bounds.
  double from = std::numeric_limits<double>::max(), to = std::numeric_limits<double>::lowest();
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 c((corner & 1) != 0 ? cell.hi.x() : cell.lo.x(),
                 (corner & 2) != 0 ? cell.hi.y() : cell.lo.y(),
                 (corner & 4) != 0 ? cell.hi.z() : cell.lo.z());
    from = std::min(from, (c - w.point).dot(axis));
    to = std::max(to, (c - w.point).dot(axis));
  }
  const auto rim = [&](int k, double along) {
    const double angle = 2.0 * std::numbers::pi * k / kCylinderFacets;
    return Vec3(w.point + along * axis + w.radius * (std::cos(angle) * a + std::sin(angle) * b));
  };
  for (int k = 0; k < kCylinderFacets; ++k) {
    WallQuad q;
    q.corners = {rim(k, from), rim(k + 1, from), rim(k + 1, to), rim(k, to)};
    q.outlined = {true, false, true, k % 4 == 0};
    quads.push_back(q);
  }
}

// A plane across a cylinder wall's axis (its base or top) as a disc of kCylinderFacets
// wedges of the cylinder's radius, outlined along the rim only.
void appendCapFacets(const WallState& plane, const WallState& cylinder,
                     std::vector<WallQuad>& quads) {
  constexpr int kCylinderFacets = 48;
  const Vec3 axis = cylinder.normal.normalized();
  const Vec3 a = axis.unitOrthogonal(), b = axis.cross(a);
  const Vec3 centre = cylinder.point + axis * (plane.point - cylinder.point).dot(axis);
  const auto rim = [&](int k) {
    const double angle = 2.0 * std::numbers::pi * k / kCylinderFacets;
    return Vec3(centre + cylinder.radius * (std::cos(angle) * a + std::sin(angle) * b));
  };
  for (int k = 0; k < kCylinderFacets; ++k) {
    WallQuad q;
    // A wedge: the centre, two rim points, and a point on the way back (no zero-length edge).
    q.corners = {centre, rim(k), rim(k + 1), 0.5 * (rim(k + 1) + centre)};
    q.outlined = {false, true, false, false};
    quads.push_back(q);
  }
}

}  // namespace

std::vector<WallQuad> wallQuads(const Frame& frame) {
  const Bounds particles = particleBounds(frame);
  // The cell: opposing axis-aligned walls bound it; the particles do where a wall is missing.
  Bounds cell = particles;
  std::array<bool, 3> has_lo{}, has_hi{};
  for (const WallState& w : frame.walls) {
    const int axis = alignedAxis(w.normal);
    if (axis < 0) continue;
    if (w.radius > 0.0) {  // an upright cylinder bounds the two other axes
      for (int u : {(axis + 1) % 3, (axis + 2) % 3}) {
        cell.lo[u] = w.point[u] - w.radius;
        cell.hi[u] = w.point[u] + w.radius;
      }
      continue;
    }
    if (w.normal[axis] > 0.0) {
      cell.lo[axis] = has_lo[axis] ? std::max(cell.lo[axis], w.point[axis]) : w.point[axis];
      has_lo[axis] = true;
    } else {
      cell.hi[axis] = has_hi[axis] ? std::min(cell.hi[axis], w.point[axis]) : w.point[axis];
      has_hi[axis] = true;
    }
  }
  const WallState* cylinder = nullptr;
  for (const WallState& w : frame.walls)
    if (w.radius > 0.0 && cylinder == nullptr) cylinder = &w;
  std::vector<WallQuad> quads;
  for (const WallState& w : frame.walls) {
    const int axis = alignedAxis(w.normal);
    if (w.radius > 0.0) {
      appendCylinderFacets(w, cell, quads);
      continue;
    }
    if (cylinder != nullptr && std::abs(std::abs(w.normal.dot(cylinder->normal)) - 1.0) < 1e-9) {
      appendCapFacets(w, *cylinder, quads);  // the cylinder's base or top: a disc
      continue;
    }
    WallQuad q;
    if (axis >= 0) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const double level = w.point[axis];
      const double us[4] = {cell.lo[u], cell.hi[u], cell.hi[u], cell.lo[u]};
      const double vs[4] = {cell.lo[v], cell.lo[v], cell.hi[v], cell.hi[v]};
      for (int k = 0; k < 4; ++k) {
        q.corners[k][axis] = level;
        q.corners[k][u] = us[k];
        q.corners[k][v] = vs[k];
      }
    } else {
      const Vec3 n = w.normal.normalized();
      const Vec3 centre = particles.centre() - n * (particles.centre() - w.point).dot(n);
      const Vec3 a = n.unitOrthogonal(), b = n.cross(a);
      const double h = 0.5 * particles.diagonal();
      q.corners = {centre - h * a - h * b, centre + h * a - h * b, centre + h * a + h * b,
                   centre - h * a + h * b};
    }
    quads.push_back(q);
  }
  return quads;
}

Bounds frameBounds(const Frame& frame) {
  Bounds b = particleBounds(frame);
  if (frame.particles.empty() && !frame.walls.empty()) {
    b = {Vec3::Constant(std::numeric_limits<double>::max()),
         Vec3::Constant(std::numeric_limits<double>::lowest())};
  }
  for (const WallQuad& q : wallQuads(frame)) {
    for (const Vec3& c : q.corners) {
      b.lo = b.lo.cwiseMin(c);
      b.hi = b.hi.cwiseMax(c);
    }
  }
  return b;
}

}  // namespace soilfabric::render

namespace soilfabric::render {

std::optional<std::int32_t> pickParticle(const Frame& frame, const std::vector<std::int32_t>& ids,
                                         double scale, const Vec3& origin, const Vec3& direction) {
  const double length = direction.norm();
  if (!(length > 0.0)) return std::nullopt;
  const Vec3 u = direction / length;
  std::optional<std::int32_t> best;
  double best_t = std::numeric_limits<double>::max();
  for (std::int32_t id : ids) {
    const std::size_t i = static_cast<std::size_t>(id);
    const double r = scale * frame.particles.radius[i];
    const Vec3 c = frame.particles.position[i] - origin;
    const double along = c.dot(u);
    const double miss2 = c.squaredNorm() - along * along;  // squared distance ray-centre
    if (miss2 > r * r) continue;
    const double t = along - std::sqrt(r * r - miss2);  // entry point
    if (t >= 0.0 && t < best_t) {
      best_t = t;
      best = id;
    }
  }
  return best;
}

}  // namespace soilfabric::render
