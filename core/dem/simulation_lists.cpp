// The Simulation's neighbour bookkeeping: particles ordered by cell, the Verlet list of
// pairs with their carried springs, the per-particle wall lists, and when to rebuild them.
#include <algorithm>
#include <array>

#include <omp.h>

#include "common/error.hpp"
#include "dem/simulation.hpp"
#include "dem/simulation_detail.hpp"
#include "dem/wall_contact.hpp"
#include "packing/sphere_grid.hpp"

namespace soilfabric::dem {

using detail::kParallelFrom;
using detail::kSpringsCarried;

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
  // Chunks of particles searched in parallel, each pair once (from the finer particle
  // of two sizes, see forEachPartner), then ordered by first particle (a counting sort
  // over the chunks in order) and partner: the same list whatever the chunks. Small
  // chunks share the search evenly between threads (4,096 particles a chunk gave 10,000
  // grains three chunks, split 2:1 between two).
  constexpr std::size_t kSearchChunk = 512;
  std::vector<std::vector<Pair>> found((n + kSearchChunk - 1) / kSearchChunk);
#pragma omp parallel for schedule(dynamic) if (n > kParallelFrom)
  for (std::size_t c = 0; c < found.size(); ++c) {
    for (std::size_t i = c * kSearchChunk, end = std::min(n, i + kSearchChunk); i < end; ++i) {
      const Vec3& pi = p_.position[i];
      const auto id = static_cast<std::int32_t>(i);
      grid.forEachPartner(id, extra, [&](std::int32_t j, const Vec3& pj, double rj) {
        const double reach = p_.radius[i] + rj + extra;
        if ((pj - pi).squaredNorm() < reach * reach)
          found[c].push_back({std::min(id, j), std::max(id, j)});
      });
    }
  }
  std::vector<std::int32_t> start(n + 1, 0);
  for (const std::vector<Pair>& chunk : found) {
    for (const Pair& pair : chunk) ++start[static_cast<std::size_t>(pair.i) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<Pair> pairs(static_cast<std::size_t>(start[n]));
  {
    std::vector<std::int32_t> next(start.begin(), start.end() - 1);
    for (const std::vector<Pair>& chunk : found) {
      for (const Pair& pair : chunk)
        pairs[static_cast<std::size_t>(next[static_cast<std::size_t>(pair.i)]++)] = pair;
    }
  }
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(pairs.begin() + start[i], pairs.begin() + start[i + 1],
              [](const Pair& x, const Pair& y) { return x.j < y.j; });
  }
  return pairs;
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
  const std::size_t n = p_.size();
  kept_pairs_.make(candidates_.size(), n > kParallelFrom,
                   [&](std::size_t first, std::size_t end, std::vector<Pair>& out) {
                     for (std::size_t k = first; k < end; ++k) {
                       const auto i = static_cast<std::size_t>(candidates_[k].i),
                                  j = static_cast<std::size_t>(candidates_[k].j);
                       const double reach = p_.radius[i] + p_.radius[j] + skin_;
                       if ((p_.position[j] - p_.position[i]).squaredNorm() < reach * reach)
                         out.push_back(candidates_[k]);
                     }
                   });
  carrySprings(shear_);
  if (features_.rolling) carrySprings(rolling_);
  kept_pairs_.joinInto(pairs_);
  built_at_ = p_.position;
  deriveListArrays();
  buildWallList(skin_);
}

void Simulation::carrySprings(std::vector<Vec3>& springs) {
  // Both lists are sorted: a merge per part of the new list, each starting where its
  // first pair would be in the old one.
  const auto before = [](const Pair& a, const Pair& b) {
    return a.i < b.i || (a.i == b.i && a.j < b.j);
  };
  resizeStorage(spare_springs_, kept_pairs_.size());
  kept_pairs_.forEachPart([&](std::size_t p) {
    const std::vector<Pair>& part = kept_pairs_.part(p);
    if (part.empty()) return;
    auto old = static_cast<std::size_t>(
        std::lower_bound(pairs_.begin(), pairs_.end(), part.front(), before) - pairs_.begin());
    Vec3* out = spare_springs_.data() + kept_pairs_.offset(p);
    for (const Pair& pair : part) {
      while (old < pairs_.size() && before(pairs_[old], pair)) ++old;
      const bool carried =
          old < pairs_.size() && pairs_[old].i == pair.i && pairs_[old].j == pair.j;
      *out++ = carried ? springs[old] : Vec3::Zero();
    }
  });
  springs.swap(spare_springs_);
}

void Simulation::buildWallList(double reach, const std::vector<Vec3>* slot_shear,
                               const std::vector<Vec3>* slot_rolling) {
  const std::size_t n = p_.size(), walls = walls_.size();
  if (walls > 255) throw InputError::field("walls", std::to_string(walls), "at most 255 walls");
  wall_entries_.make(
      n, n > kParallelFrom, [&](std::size_t first, std::size_t end, std::vector<WallEntry>& out) {
        for (std::size_t i = first; i < end; ++i) {
          // The particle's old entries, in wall order like the new ones: one merge.
          auto old = static_cast<std::size_t>(wall_near_offset_[i]);
          const auto old_end = static_cast<std::size_t>(wall_near_offset_[i + 1]);
          for (std::size_t w = 0; w < walls; ++w) {
            while (old < old_end && wall_near_[old] < w) ++old;
            const bool had = old < old_end && wall_near_[old] == w;
            const std::size_t slot = i * walls + w;
            const Vec3 s = had ? wall_shear_[old] : slot_shear ? (*slot_shear)[slot] : Vec3::Zero();
            const Vec3 r = had            ? wall_rolling_[old]
                           : slot_rolling ? (*slot_rolling)[slot]
                                          : Vec3::Zero();
            const double o = had ? wall_overlap_[old] : 0.0;
            // A gap below the reach, or a contact still open (springs or overlap), keeps the
            // wall in the particle's list.
            if (wallGap(walls_[w], p_.position[i], p_.radius[i]) < reach || s != Vec3::Zero() ||
                r != Vec3::Zero() || o != 0.0) {
              out.push_back({s, r, had ? wall_particle_force_[old] : Vec3::Zero(),
                             had ? wall_fn_[old] : 0.0, o, static_cast<std::int32_t>(i),
                             static_cast<std::uint8_t>(w)});
            }
          }
        }
      });
  // The entries side by side per quantity, as the force loop reads them.
  const std::size_t entries = wall_entries_.size();
  resizeStorage(wall_near_, entries);
  resizeStorage(wall_owner_, entries);
  resizeStorage(wall_shear_, entries);
  resizeStorage(wall_rolling_, entries);
  resizeStorage(wall_fn_, entries);
  resizeStorage(wall_overlap_, entries);
  resizeStorage(wall_particle_force_, entries);
  wall_near_offset_.resize(n + 1);
  wall_entries_.forEachPart([&](std::size_t p) {
    const std::vector<WallEntry>& part = wall_entries_.part(p);
    std::size_t e = wall_entries_.offset(p), q = 0;
    for (std::size_t i = wall_entries_.firstItem(p); i < wall_entries_.firstItem(p + 1); ++i) {
      wall_near_offset_[i] = static_cast<std::int32_t>(e);
      for (; q < part.size() && static_cast<std::size_t>(part[q].owner) == i; ++q, ++e) {
        const WallEntry& entry = part[q];
        wall_near_[e] = entry.wall;
        wall_owner_[e] = entry.owner;
        wall_shear_[e] = entry.shear;
        wall_rolling_[e] = entry.rolling;
        wall_fn_[e] = entry.fn;
        wall_overlap_[e] = entry.overlap;
        wall_particle_force_[e] = entry.force;
      }
    }
  });
  wall_near_offset_[n] = static_cast<std::int32_t>(entries);
  walls_built_at_.resize(walls);
  for (std::size_t w = 0; w < walls; ++w) walls_built_at_[w] = walls_[w].point;
}

void Simulation::deriveListArrays() {
  const std::size_t n = p_.size();
  const std::size_t m = pairs_.size();
  // The storage is reused (resizeStorage), and every entry is written below.
  resizeStorage(pair_result_, m);
  resizeStorage(pair_rolling_moment_, features_.rolling ? m : 0);
  resizeStorage(pair_fn_, m);
  resizeStorage(pair_overlap_, m);
  // Damping depends on the pair's masses only: computed here, not at every step (the
  // restitution conversion is solved once per law).
  resizeStorage(pair_m_eff_, m);
  resizeStorage(pair_gn_, m);
  const NormalDamping damping(settings_.particle);
  const bool rolling = features_.rolling;
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::size_t k = 0; k < m; ++k) {
    pair_result_[k] = PairResult{};
    if (rolling) pair_rolling_moment_[k].setZero();
    pair_fn_[k] = 0.0;
    // A pair whose springs came over from the old list (or a checkpoint) is marked with a
    // negative overlap, so the force loop clears them if it finds the pair apart; every
    // other pair at 0 has zero springs, and an apart pair costs no spring reads.
    const bool springs = shear_[k] != Vec3::Zero() || (rolling && rolling_[k] != Vec3::Zero());
    pair_overlap_[k] = springs ? kSpringsCarried : 0.0;
    const auto i = static_cast<std::size_t>(pairs_[k].i), j = static_cast<std::size_t>(pairs_[k].j);
    pair_m_eff_[k] = mass_[i] * mass_[j] / (mass_[i] + mass_[j]);
    pair_gn_[k] = damping(pair_m_eff_[k]);
  }
  listPairsBySecond();
}

void Simulation::listPairsBySecond() {
  const std::size_t n = p_.size(), m = pairs_.size();
  second_offset_.resize(n + 1);
  resizeStorage(second_pair_, m);
  reach_up_to_.resize(n);
  // Each part of the particles is one thread's: the furthest partner of each of its
  // particles, then of each particle or one before it, then the pairs whose second
  // particle is one of its own. Between the steps, a barrier.
  const std::size_t parts =
      n > kParallelFrom ? static_cast<std::size_t>(std::max(omp_get_max_threads(), 1)) : 1;
  std::vector<std::size_t> bound(parts + 1);
  for (std::size_t p = 0; p <= parts; ++p) bound[p] = n * p / parts;
  std::vector<std::int32_t> part_reach(parts, -1), part_count(parts, 0);
  const int team = static_cast<int>(parts);
#pragma omp parallel num_threads(team) if (parts > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num()),
               threads = static_cast<std::size_t>(omp_get_num_threads());
    for (std::size_t p = t; p < parts; p += threads) {
      std::int32_t furthest = -1;
      auto k = static_cast<std::size_t>(firstPairOf(bound[p]));
      for (std::size_t i = bound[p]; i < bound[p + 1]; ++i) {
        for (; k < m && static_cast<std::size_t>(pairs_[k].i) == i; ++k)
          furthest = std::max(furthest, pairs_[k].j);
        reach_up_to_[i] = furthest;
      }
      part_reach[p] = furthest;
    }
#pragma omp barrier
    for (std::size_t p = t; p < parts; p += threads) {
      std::int32_t before = -1;
      for (std::size_t q = 0; q < p; ++q) before = std::max(before, part_reach[q]);
      for (std::size_t i = bound[p]; i < bound[p + 1]; ++i)
        reach_up_to_[i] = std::max(reach_up_to_[i], before);
    }
#pragma omp barrier
    // The pairs with a second particle in [bound[p], bound[p + 1]) have their first below
    // the end, and at or after the first particle reaching the start.
    std::vector<std::pair<std::size_t, std::size_t>> scanned;
    for (std::size_t p = t; p < parts; p += threads) {
      const auto from_particle =
          static_cast<std::size_t>(std::lower_bound(reach_up_to_.begin(), reach_up_to_.end(),
                                                    static_cast<std::int32_t>(bound[p])) -
                                   reach_up_to_.begin());
      const auto from =
                     static_cast<std::size_t>(firstPairOf(std::min(from_particle, bound[p + 1]))),
                 to = static_cast<std::size_t>(firstPairOf(bound[p + 1]));
      scanned.emplace_back(from, to);
      for (std::size_t i = bound[p]; i < bound[p + 1]; ++i) second_offset_[i] = 0;
      for (std::size_t k = from; k < to; ++k) {
        const auto j = static_cast<std::size_t>(pairs_[k].j);
        if (j >= bound[p] && j < bound[p + 1]) ++second_offset_[j];
      }
      std::int32_t count = 0;
      for (std::size_t i = bound[p]; i < bound[p + 1]; ++i) count += second_offset_[i];
      part_count[p] = count;
    }
#pragma omp barrier
    // second_offset_[j] becomes the end of j's pairs; placing them from the last down
    // moves it to their start, and leaves each particle's pairs in list order.
    for (std::size_t p = t, s = 0; p < parts; p += threads, ++s) {
      std::int32_t end = 0;
      for (std::size_t q = 0; q < p; ++q) end += part_count[q];
      for (std::size_t i = bound[p]; i < bound[p + 1]; ++i) {
        end += second_offset_[i];
        second_offset_[i] = end;
      }
      const auto [from, to] = scanned[s];
      for (std::size_t k = to; k-- > from;) {
        const auto j = static_cast<std::size_t>(pairs_[k].j);
        if (j >= bound[p] && j < bound[p + 1])
          second_pair_[static_cast<std::size_t>(--second_offset_[j])] =
              static_cast<std::int32_t>(k);
      }
    }
  }
  second_offset_[n] = static_cast<std::int32_t>(m);
}

void Simulation::releaseListScratch() {
  kept_pairs_ = {};
  wall_entries_ = {};
  std::vector<Vec3>().swap(spare_springs_);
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
