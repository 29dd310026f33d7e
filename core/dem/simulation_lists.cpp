// The Simulation's neighbour bookkeeping: particles ordered by cell, the Verlet list of
// pairs with their carried springs, the per-particle wall lists, and when to rebuild them.
#include <algorithm>
#include <array>

#include "common/error.hpp"
#include "dem/simulation.hpp"
#include "dem/simulation_detail.hpp"
#include "dem/wall_contact.hpp"
#include "packing/sphere_grid.hpp"

namespace soilfabric::dem {

using detail::kParallelFrom;
using detail::kSpringsCarried;

namespace {

// A list made chunk by chunk in parallel, produce(first, end, out) appending what items
// [first, end) give, the chunks joined in order: the same list whatever the thread count.
template <typename Item, typename Produce>
std::vector<Item> joinedChunks(std::size_t items, std::size_t chunk, bool parallel,
                               Produce&& produce) {
  const std::size_t chunks = (items + chunk - 1) / chunk;
  std::vector<std::vector<Item>> parts(chunks);
#pragma omp parallel for schedule(dynamic) if (parallel)
  for (std::size_t c = 0; c < chunks; ++c)
    produce(c * chunk, std::min(items, (c + 1) * chunk), parts[c]);
  std::size_t total = 0;
  for (const std::vector<Item>& part : parts) total += part.size();
  std::vector<Item> joined;
  joined.reserve(total);
  for (const std::vector<Item>& part : parts) joined.insert(joined.end(), part.begin(), part.end());
  return joined;
}

}  // namespace

// Neighbours in space become neighbours in memory: particles sorted by the cell (one
// largest diameter wide) they start in, z slowest. Ids are kept in id_of_.
void Simulation::orderByCell() {
  const std::size_t n = p_.size();
  id_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) id_of_[i] = static_cast<std::int32_t>(i);
  if (n < 2) return;
  Vec3 lo = p_.position[0];
  for (const Vec3& x : p_.position) lo = lo.cwiseMin(x);
  const double cell = 2.0 * *std::max_element(p_.radius.begin(), p_.radius.end());
  std::vector<std::array<std::int64_t, 3>> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = (p_.position[i] - lo) / cell;
    key[i] = {static_cast<std::int64_t>(c.z()), static_cast<std::int64_t>(c.y()),
              static_cast<std::int64_t>(c.x())};
  }
  std::stable_sort(id_of_.begin(), id_of_.end(), [&](std::int32_t a, std::int32_t b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  const auto permute = [&](auto& values) {
    auto copy = values;
    for (std::size_t i = 0; i < n; ++i) values[i] = copy[static_cast<std::size_t>(id_of_[i])];
  };
  permute(p_.position);
  permute(p_.velocity);
  permute(p_.angular_velocity);
  permute(p_.radius);
  permute(p_.density);
  permute(p_.interval);
  permute(p_.fabric);
  permute(p_.fixed);
}

std::vector<Simulation::Pair> Simulation::searchPairs(double extra) const {
  const std::size_t n = p_.size();
  if (n < 2) return {};
  Vec3 lo = p_.position[0], hi = p_.position[0];
  for (const Vec3& x : p_.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const auto [r_min, r_max] = std::minmax_element(p_.radius.begin(), p_.radius.end());
  // A few cells per particle at most: the list is rebuilt often, and a scattered set
  // (particles flying off) must not allocate a huge grid each time.
  SphereGrid grid(lo, hi, *r_min, *r_max, 4.0 * static_cast<double>(n) + 1024.0);
  for (std::size_t i = 0; i < n; ++i)
    grid.insert(static_cast<std::int32_t>(i), p_.position[i], p_.radius[i]);
  // Chunks of particles searched in parallel, each particle's partners sorted: the
  // chunks hold increasing i, so their concatenation is the sorted list whatever their
  // size. Small ones share the search evenly between threads (4,096 particles a chunk
  // gave 10,000 grains three chunks, split 2:1 between two threads).
  constexpr std::size_t kSearchChunk = 512;
  return joinedChunks<Pair>(
      n, kSearchChunk, n > kParallelFrom,
      [&](std::size_t first, std::size_t end, std::vector<Pair>& out) {
        for (std::size_t i = first; i < end; ++i) {
          const Vec3& pi = p_.position[i];
          const auto id = static_cast<std::int32_t>(i);
          const std::size_t listed = out.size();
          const auto partner = [&](std::int32_t j, const Vec3& pj, double rj) {
            const double reach = p_.radius[i] + rj + extra;
            if ((pj - pi).squaredNorm() < reach * reach) out.push_back({id, j});
            return true;
          };
          grid.forEachNearAbove(pi, p_.radius[i] + extra, id, partner);
          std::sort(out.begin() + static_cast<std::ptrdiff_t>(listed), out.end(),
                    [](const Pair& x, const Pair& y) { return x.j < y.j; });
        }
      });
}

bool Simulation::candidatesCover() const {
  const std::size_t n = p_.size();
  if (candidates_built_at_.size() != n) return false;
  // A pair within reach now was within reach + 2 D when the candidates were searched, D
  // the largest displacement since: they hold every such pair while 2 D stays below their
  // extra reach over the skin (with a margin for rounding).
  const double allowed = 0.49 * (kCandidateSkins - 1.0) * skin_;
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (n > kParallelFrom)
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, (p_.position[i] - candidates_built_at_[i]).squaredNorm());
  return worst < allowed * allowed;
}

void Simulation::buildNeighbourList() {
  // The grid search is the list build's dearest part: it looks for the pairs within a
  // wider reach (the candidates), kept over several builds, and each build keeps those
  // within the skin, a linear pass. Both test the same distance with the same expression,
  // so the list is the one a search of its own would give, in the same order.
  if (!candidatesCover()) {
    candidates_ = searchPairs(kCandidateSkins * skin_);
    candidates_built_at_ = p_.position;
  }
  constexpr std::size_t kFilterChunk = 4096;
  std::vector<Pair> pairs =
      joinedChunks<Pair>(candidates_.size(), kFilterChunk, candidates_.size() > kFilterChunk,
                         [&](std::size_t first, std::size_t end, std::vector<Pair>& out) {
                           for (std::size_t k = first; k < end; ++k) {
                             const auto i = static_cast<std::size_t>(candidates_[k].i),
                                        j = static_cast<std::size_t>(candidates_[k].j);
                             const double reach = p_.radius[i] + p_.radius[j] + skin_;
                             if ((p_.position[j] - p_.position[i]).squaredNorm() < reach * reach)
                               out.push_back(candidates_[k]);
                           }
                         });
  // Carry tangential springs over from the old list (both sorted: a merge per chunk of
  // the new list, each starting where its first pair would be in the old one).
  std::vector<Vec3> shear(pairs.size()), rolling(pairs.size());
  const auto before = [](const Pair& a, const Pair& b) {
    return a.i < b.i || (a.i == b.i && a.j < b.j);
  };
  const std::size_t merges = (pairs.size() + kFilterChunk - 1) / kFilterChunk;
#pragma omp parallel for schedule(static) if (pairs.size() > kFilterChunk)
  for (std::size_t c = 0; c < merges; ++c) {
    const std::size_t first = c * kFilterChunk, end = std::min(pairs.size(), first + kFilterChunk);
    auto old = static_cast<std::size_t>(
        std::lower_bound(pairs_.begin(), pairs_.end(), pairs[first], before) - pairs_.begin());
    for (std::size_t k = first; k < end; ++k) {
      while (old < pairs_.size() && before(pairs_[old], pairs[k])) ++old;
      const bool carried =
          old < pairs_.size() && pairs_[old].i == pairs[k].i && pairs_[old].j == pairs[k].j;
      shear[k] = carried ? shear_[old] : Vec3::Zero();
      rolling[k] = carried ? rolling_[old] : Vec3::Zero();
    }
  }
  pairs_ = std::move(pairs);
  shear_ = std::move(shear);
  rolling_ = std::move(rolling);
  built_at_ = p_.position;
  deriveListArrays();
  buildWallList(skin_);
}

void Simulation::buildWallList(double reach, const std::vector<Vec3>* slot_shear,
                               const std::vector<Vec3>* slot_rolling) {
  const std::size_t n = p_.size(), walls = walls_.size();
  if (walls > 255) throw InputError::field("walls", std::to_string(walls), "at most 255 walls");
  std::vector<std::int32_t> offset(n + 1, 0);
  std::vector<std::uint8_t> near;
  std::vector<Vec3> shear, rolling, force;
  std::vector<double> fn, overlap;
  std::vector<std::int32_t> owner;
  for (std::size_t i = 0; i < n; ++i) {
    // The particle's old entries, in wall order like the new ones: one merge.
    auto old = static_cast<std::size_t>(wall_near_offset_[i]);
    const auto old_end = static_cast<std::size_t>(wall_near_offset_[i + 1]);
    for (std::size_t w = 0; w < walls; ++w) {
      while (old < old_end && wall_near_[old] < w) ++old;
      const bool had = old < old_end && wall_near_[old] == w;
      const std::size_t slot = i * walls + w;
      const Vec3 s = had ? wall_shear_[old] : slot_shear ? (*slot_shear)[slot] : Vec3::Zero();
      const Vec3 r = had ? wall_rolling_[old] : slot_rolling ? (*slot_rolling)[slot] : Vec3::Zero();
      const double o = had ? wall_overlap_[old] : 0.0;
      // A gap below the reach, or a contact still open (springs or overlap), keeps the
      // wall in the particle's list.
      if (wallGap(walls_[w], p_.position[i], p_.radius[i]) < reach || s != Vec3::Zero() ||
          r != Vec3::Zero() || o != 0.0) {
        near.push_back(static_cast<std::uint8_t>(w));
        shear.push_back(s);
        rolling.push_back(r);
        overlap.push_back(o);
        fn.push_back(had ? wall_fn_[old] : 0.0);
        force.push_back(had ? wall_particle_force_[old] : Vec3::Zero());
        owner.push_back(static_cast<std::int32_t>(i));
      }
    }
    offset[i + 1] = static_cast<std::int32_t>(near.size());
  }
  wall_near_offset_ = std::move(offset);
  wall_near_ = std::move(near);
  wall_owner_ = std::move(owner);
  wall_shear_ = std::move(shear);
  wall_rolling_ = std::move(rolling);
  wall_fn_ = std::move(fn);
  wall_overlap_ = std::move(overlap);
  wall_particle_force_ = std::move(force);
  walls_built_at_.resize(walls);
  for (std::size_t w = 0; w < walls; ++w) walls_built_at_[w] = walls_[w].point;
}

void Simulation::deriveListArrays() {
  const std::size_t n = p_.size();
  const std::size_t m = pairs_.size();
  pair_result_.assign(m, PairResult{});
  pair_rolling_moment_.assign(features_.rolling ? m : 0, Vec3::Zero());
  pair_fn_.assign(m, 0.0);
  // A pair whose springs came over from the old list (or a checkpoint) is marked with a
  // negative overlap, so the force loop clears them if it finds the pair apart; every
  // other pair at 0 has zero springs, and an apart pair costs no spring reads.
  pair_overlap_.resize(m);
  // Damping depends on the pair's masses only: computed here, not at every step (the
  // restitution conversion is solved once per law).
  pair_m_eff_.resize(m);
  pair_gn_.resize(m);
  const NormalDamping damping(settings_.particle);
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::size_t k = 0; k < m; ++k) {
    const bool springs = shear_[k] != Vec3::Zero() || rolling_[k] != Vec3::Zero();
    pair_overlap_[k] = springs ? kSpringsCarried : 0.0;
    const auto i = static_cast<std::size_t>(pairs_[k].i), j = static_cast<std::size_t>(pairs_[k].j);
    pair_m_eff_[k] = mass_[i] * mass_[j] / (mass_[i] + mass_[j]);
    pair_gn_[k] = damping(pair_m_eff_[k]);
  }
  // The pairs of each particle as their second, in list order, and the furthest partner
  // of each particle or one before it (the list is sorted by the first).
  second_offset_.assign(n + 1, 0);
  for (const Pair& pr : pairs_) ++second_offset_[static_cast<std::size_t>(pr.j) + 1];
  for (std::size_t i = 0; i < n; ++i) second_offset_[i + 1] += second_offset_[i];
  second_pair_.assign(m, 0);
  std::vector<std::int32_t> fill(second_offset_.begin(), second_offset_.end() - 1);
  for (std::size_t k = 0; k < m; ++k) {
    const auto j = static_cast<std::size_t>(pairs_[k].j);
    second_pair_[static_cast<std::size_t>(fill[j]++)] = static_cast<std::int32_t>(k);
  }
  reach_up_to_.assign(n, -1);
  std::int32_t furthest = -1;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (; k < m && static_cast<std::size_t>(pairs_[k].i) == i; ++k)
      furthest = std::max(furthest, pairs_[k].j);
    reach_up_to_[i] = furthest;
  }
}

bool Simulation::needsRebuild(double moved2) const {
  const double limit = 0.25 * skin_ * skin_;  // half the skin, squared
  // A wall that moved half the skin towards a particle may close a gap of the skin with
  // it (the particle moving the other half).
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (wallShift(walls_[w], walls_built_at_[w]) > 0.5 * skin_) return true;
  }
  return moved2 > limit;
}

}  // namespace soilfabric::dem
