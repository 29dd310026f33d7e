#pragma once
// Benchmarks of drawing need a compacted specimen's contact network; compacting 77k grains
// takes hours here, so they use this stand-in of the same size (docs/benchmarks.md).

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>
#include <vector>

#include "model/frame.hpp"

namespace soilfabric::bench {

/// A stand-in contact network for a packed specimen: every pair closer than 1e-6 of their
/// radii sum (the packing's tangent spheres), normal forces drawn from an exponential
/// distribution of mean 1 N (the shape measured in granular packings, Radjai et al. 1996),
/// and PF = particles with 4 or more such contacts. Found through a uniform grid of cells
/// one largest diameter wide.
inline void addTouchingContacts(Frame& frame) {
  const ParticleSet& p = frame.particles;
  const double cell = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> grid;
  auto key = [cell](const Vec3& x, int dx, int dy, int dz) {
    const auto c = [cell](double v, int d) {
      return static_cast<std::int64_t>(std::floor(v / cell)) + d;
    };
    return (c(x.x(), dx) * 100003 + c(x.y(), dy)) * 100003 + c(x.z(), dz);
  };
  for (std::size_t i = 0; i < p.size(); ++i)
    grid[key(p.position[i], 0, 0, 0)].push_back(static_cast<std::int32_t>(i));
  std::mt19937_64 random(7);
  std::exponential_distribution<double> force(1.0);
  std::vector<int> count(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(p.position[i], dx, dy, dz));
          if (it == grid.end()) continue;
          for (std::int32_t j : it->second) {
            if (j <= static_cast<std::int32_t>(i)) continue;
            const double gap = (p.position[i] - p.position[static_cast<std::size_t>(j)]).norm() -
                               p.radius[i] - p.radius[static_cast<std::size_t>(j)];
            if (gap > 1e-6 * (p.radius[i] + p.radius[static_cast<std::size_t>(j)])) continue;
            frame.contacts.push_back({static_cast<std::int32_t>(i), j, force(random), 0.0, 0.0});
            ++count[i];
            ++count[static_cast<std::size_t>(j)];
          }
        }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    frame.particles.fabric[i] =
        count[i] >= 4 ? FabricClass::PrimaryFabric : FabricClass::LooseParticle;
}

}  // namespace soilfabric::bench
