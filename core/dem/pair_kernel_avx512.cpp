// Compiled with -mavx512f -mavx512dq -mavx512vl -ffp-contract=off (core/CMakeLists.txt): only
// intrinsics and plain types here, see pair_kernel.hpp.
#include <immintrin.h>

#include "dem/pair_kernel.hpp"

namespace soilfabric::dem {

namespace {

struct V3 {
  __m512d x, y, z;
};

// Each helper keeps the association of the scalar law's Eigen expressions:
// a.dot(b) = (ax bx + ay by) + az bz, a.cross(b) per component as Eigen writes it.
inline __m512d dot(const V3& a, const V3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(__m512d s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 blend(__mmask8 take_b, const V3& a, const V3& b) {
  return {_mm512_mask_blend_pd(take_b, a.x, b.x), _mm512_mask_blend_pd(take_b, a.y, b.y),
          _mm512_mask_blend_pd(take_b, a.z, b.z)};
}
inline V3 zeroUnless(__mmask8 keep, const V3& a) {
  return {_mm512_maskz_mov_pd(keep, a.x), _mm512_maskz_mov_pd(keep, a.y),
          _mm512_maskz_mov_pd(keep, a.z)};
}
// The vectors of three doubles at base + 3 * index[lane], eight lanes: a masked load per
// lane and an in-register transpose. Gathers gave the same values 2.7 times slower
// (AMD EPYC, AVX-512: 6.4 against 2.4 ns for eight vectors).
inline V3 load3At(const double* base, const std::int32_t* index) {
  const auto at = [&](int lane) { return _mm256_maskz_loadu_pd(0x7, base + 3 * index[lane]); };
  const auto join = [](__m256d low, __m256d high) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(low), high, 1);
  };
  // Lanes 0 and 2, 1 and 3, 4 and 6, 5 and 7 side by side; unpacking two of them gives
  // (x x | z z | x x | z z) and (y y | . . | y y | . .) for four lanes in order.
  const __m512d a = join(at(0), at(2)), b = join(at(1), at(3)), c = join(at(4), at(6)),
                d = join(at(5), at(7));
  const __m512d xz_low = _mm512_unpacklo_pd(a, b), y_low = _mm512_unpackhi_pd(a, b),
                xz_high = _mm512_unpacklo_pd(c, d), y_high = _mm512_unpackhi_pd(c, d);
  return {_mm512_shuffle_f64x2(xz_low, xz_high, 0x88), _mm512_shuffle_f64x2(y_low, y_high, 0x88),
          _mm512_shuffle_f64x2(xz_low, xz_high, 0xDD)};
}
inline void scatter(double* base, __mmask8 m, __m256i index, __m512d v) {
  _mm512_mask_i32scatter_pd(base, m, index, v, 8);
}

// Eight consecutive vectors of three doubles (the pairs' springs) as three registers, and
// back: contiguous loads and stores with in-register shuffles, instead of gathers and
// scatters. `count` (1-8) vectors are read or written, the rest of the lanes zero.
struct Span3 {
  __mmask8 m0, m1, m2;  // the doubles 0-7, 8-15, 16-23 of the span that exist
  explicit Span3(std::int64_t count) {
    const int total = 3 * static_cast<int>(count < 8 ? count : 8);
    const auto part = [total](int from) {
      const int n = total - from;
      return n >= 8 ? __mmask8(0xFF) : n <= 0 ? __mmask8(0) : __mmask8((1u << n) - 1u);
    };
    m0 = part(0);
    m1 = part(8);
    m2 = part(16);
  }
};
inline V3 load3(const double* p, const Span3& span) {
  const __m512d r0 = _mm512_maskz_loadu_pd(span.m0, p), r1 = _mm512_maskz_loadu_pd(span.m1, p + 8),
                r2 = _mm512_maskz_loadu_pd(span.m2, p + 16);
  const auto pick = [&](__m512i first, __m512i second) {
    return _mm512_permutex2var_pd(_mm512_permutex2var_pd(r0, first, r1), second, r2);
  };
  return {pick(_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0),
               _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13)),
          pick(_mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0),
               _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14)),
          pick(_mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0),
               _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15))};
}
// v as eight consecutive vectors of three doubles, in three registers (store3's layout).
inline void interleave3(const V3& v, __m512d out[3]) {
  const auto put = [&](__m512i xy, __m512i with_z) {
    return _mm512_permutex2var_pd(_mm512_permutex2var_pd(v.x, xy, v.y), with_z, v.z);
  };
  out[0] =
      put(_mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), _mm512_setr_epi64(0, 1, 8, 3, 4, 9, 6, 7));
  out[1] = put(_mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5),
               _mm512_setr_epi64(10, 1, 2, 11, 4, 5, 12, 7));
  out[2] = put(_mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0),
               _mm512_setr_epi64(0, 13, 2, 3, 14, 5, 6, 15));
}
inline void store3(double* p, const Span3& span, const V3& v) {
  __m512d r[3];
  interleave3(v, r);
  _mm512_mask_storeu_pd(p, span.m0, r[0]);
  _mm512_mask_storeu_pd(p + 8, span.m1, r[1]);
  _mm512_mask_storeu_pd(p + 16, span.m2, r[2]);
}

// Where each double of eight consecutive pairs of vectors (a, b), six doubles a pair,
// comes from in a and b interleaved (interleave3): output register r takes from a's
// registers a_reg[r] and a_reg[r] + 1 at a_index, from b's likewise where b_lanes is set.
struct Store6Plan {
  int a_reg[6] = {}, b_reg[6] = {};
  long long a_index[6][8] = {}, b_index[6][8] = {};
  unsigned b_lanes[6] = {};
};
constexpr Store6Plan makeStore6Plan() {
  Store6Plan plan;
  for (int r = 0; r < 6; ++r) {
    int a_first = 1, b_first = 1;  // at most the second register: the pair read is r, r + 1
    for (int e = 0; e < 8; ++e) {
      const int g = 8 * r + e, pair = g / 6, c = g % 6, flat = 3 * pair + c % 3;
      int& first = c < 3 ? a_first : b_first;
      first = flat / 8 < first ? flat / 8 : first;
    }
    plan.a_reg[r] = a_first;
    plan.b_reg[r] = b_first;
    for (int e = 0; e < 8; ++e) {
      const int g = 8 * r + e, pair = g / 6, c = g % 6, flat = 3 * pair + c % 3;
      if (c < 3) {
        plan.a_index[r][e] = flat - 8 * a_first;
      } else {
        plan.b_index[r][e] = flat - 8 * b_first;
        plan.b_lanes[r] |= 1u << e;
      }
    }
  }
  return plan;
}
constexpr Store6Plan kStore6 = makeStore6Plan();

// `count` (1-8) pairs of vectors (a, b) stored as six consecutive doubles each (a pair
// result's layout): contiguous stores instead of six scatters (16 ns for eight pairs on
// this processor against 5.5 for the stores).
inline void store6(double* p, std::int64_t count, const V3& a, const V3& b) {
  __m512d a3[3], b3[3];
  interleave3(a, a3);
  interleave3(b, b3);
  const int total = 6 * static_cast<int>(count < 8 ? count : 8);
  for (int r = 0; r < 6; ++r) {
    const int n = total - 8 * r;
    if (n <= 0) break;
    const __mmask8 part = n >= 8 ? __mmask8(0xFF) : __mmask8((1u << n) - 1u);
    const __m512d from_a = _mm512_permutex2var_pd(
        a3[kStore6.a_reg[r]], _mm512_loadu_si512(kStore6.a_index[r]), a3[kStore6.a_reg[r] + 1]);
    const __m512d from_b = _mm512_permutex2var_pd(
        b3[kStore6.b_reg[r]], _mm512_loadu_si512(kStore6.b_index[r]), b3[kStore6.b_reg[r] + 1]);
    _mm512_mask_storeu_pd(p + 8 * r, part,
                          _mm512_mask_blend_pd(__mmask8(kStore6.b_lanes[r]), from_a, from_b));
  }
}

// Spring kept in the tangent plane at its length, as linearContact (simulation.cpp) and
// rollingMoment (rolling_resistance.hpp) keep the tangential and the rolling spring.
inline V3 keepInPlane(V3 s, const V3& n) {
  const __m512d length2 = dot(s, s);
  s = s - dot(s, n) * n;
  const __m512d projected2 = dot(s, s);
  const __mmask8 tilted = _mm512_cmp_pd_mask(projected2, _mm512_setzero_pd(), _CMP_GT_OQ);
  return blend(tilted, s, _mm512_sqrt_pd(length2 / projected2) * s);
}

// Each touching pair's force and torques added to both particles (to the second only
// below second_below), lane by lane in reverse list order, as the scalar loop adds them
// (f_i += F, t_i -= r_i L, t_i += M, f_j -= F, t_j -= r_j L, t_j -= M).
template <bool Rolling>
inline void addToParticles(const PairKernelArrays& a, __mmask8 touch, const std::int32_t* first,
                           const std::int32_t* second, const V3& force, const V3& lever,
                           const V3& moment) {
  alignas(64) double f[3][8], l[3][8], m[3][8];
  _mm512_store_pd(f[0], force.x);
  _mm512_store_pd(f[1], force.y);
  _mm512_store_pd(f[2], force.z);
  _mm512_store_pd(l[0], lever.x);
  _mm512_store_pd(l[1], lever.y);
  _mm512_store_pd(l[2], lever.z);
  if (Rolling) {
    _mm512_store_pd(m[0], moment.x);
    _mm512_store_pd(m[1], moment.y);
    _mm512_store_pd(m[2], moment.z);
  }
  for (int lane = 7; lane >= 0; --lane) {
    if (((touch >> lane) & 1u) == 0) continue;
    const std::int64_t pi = first[lane], pj = second[lane];
    double* fi = a.force + 3 * pi;
    double* ti = a.torque + 3 * pi;
    const double ri = a.radius[pi];
    for (int c = 0; c < 3; ++c) fi[c] += f[c][lane];
    for (int c = 0; c < 3; ++c) ti[c] -= ri * l[c][lane];
    if (Rolling) {
      for (int c = 0; c < 3; ++c) ti[c] += m[c][lane];
    }
    if (pj >= a.second_below) continue;
    double* fj = a.force + 3 * pj;
    double* tj = a.torque + 3 * pj;
    const double rj = a.radius[pj];
    for (int c = 0; c < 3; ++c) fj[c] -= f[c][lane];
    for (int c = 0; c < 3; ++c) tj[c] -= rj * l[c][lane];
    if (Rolling) {
      for (int c = 0; c < 3; ++c) tj[c] -= m[c][lane];
    }
  }
}

template <bool Rolling>
void run(const PairKernelArrays& a, std::int64_t begin, std::int64_t end) {
  const __m256i lane3 = _mm256_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21);
  const __m256i lane6 = _mm256_setr_epi32(0, 6, 12, 18, 24, 30, 36, 42);
  const __m512i split = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 1, 3, 5, 7, 9, 11, 13, 15);
  const __m512d zero = _mm512_setzero_pd();
  const __m512d kn = _mm512_set1_pd(a.kn), kt = _mm512_set1_pd(a.kt), mu = _mm512_set1_pd(a.mu),
                dt = _mm512_set1_pd(a.dt), minus_kt = _mm512_set1_pd(-a.kt),
                minus_gt = _mm512_set1_pd(-a.gt);
  // From the last block of eight down, for the sums' order (pair_kernel.hpp).
  for (std::int64_t k = end > begin ? begin + (end - begin - 1) / 8 * 8 : begin - 8; k >= begin;
       k -= 8) {
    const std::int64_t left = end - k;
    const __mmask8 tail = left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1u);
    const __mmask16 tail16 = left >= 8 ? __mmask16(0xFFFF) : __mmask16((1u << (2 * left)) - 1u);
    // Lanes past the end read particle 0: valid memory, and never stored.
    const __m512i ij =
        _mm512_permutexvar_epi32(split, _mm512_maskz_loadu_epi32(tail16, a.pairs + 2 * k));
    const __m256i i = _mm512_castsi512_si256(ij), j = _mm512_extracti64x4_epi64(ij, 1);
    alignas(32) std::int32_t first[8], second[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(first), i);
    _mm256_store_si256(reinterpret_cast<__m256i*>(second), j);
    const V3 d = load3At(a.position, first) - load3At(a.position, second);
    const __m512d ri = _mm512_i32gather_pd(i, a.radius, 8),
                  rj = _mm512_i32gather_pd(j, a.radius, 8);
    const __m512d reach = ri + rj;
    const __m512d distance2 = dot(d, d);
    // Touching: distance2 < reach^2, distance2 > 0 and overlap > 0, as the scalar loop
    // tells "apart" (unordered comparisons count as apart there too).
    __mmask8 touch = _mm512_cmp_pd_mask(distance2, reach * reach, _CMP_LT_OQ) &
                     _mm512_cmp_pd_mask(distance2, zero, _CMP_NLE_UQ) & tail;
    const __m512d distance = _mm512_sqrt_pd(distance2);
    const __m512d overlap = reach - distance;
    touch &= _mm512_cmp_pd_mask(overlap, zero, _CMP_NLE_UQ);
    const __m512d old_overlap = _mm512_maskz_loadu_pd(tail, a.overlap + k);
    // Apart pairs that touched at their last computation are cleared; the others are zero.
    const __mmask8 clear = ~touch & _mm512_cmp_pd_mask(old_overlap, zero, _CMP_NEQ_UQ) & tail;
    const __mmask8 write = touch | clear;
    if (write == 0) continue;
    double* shear = a.shear + 3 * k;
    double* result = a.result + 6 * k;
    if (touch == 0) {
      for (int c = 0; c < 3; ++c) scatter(shear + c, clear, lane3, zero);
      for (int c = 0; c < 6; ++c) scatter(result + c, clear, lane6, zero);
      if (Rolling) {
        for (int c = 0; c < 3; ++c) scatter(a.rolling_spring + 3 * k + c, clear, lane3, zero);
        for (int c = 0; c < 3; ++c) scatter(a.rolling_moment + 3 * k + c, clear, lane3, zero);
      }
      _mm512_mask_storeu_pd(a.overlap + k, clear, zero);
      _mm512_mask_storeu_pd(a.fn + k, clear, zero);
      continue;
    }
    const V3 n = {d.x / distance, d.y / distance, d.z / distance};
    const V3 arm_i = (-ri) * n, arm_j = rj * n;
    const V3 spin_i = load3At(a.spin, first), spin_j = load3At(a.spin, second);
    const V3 v_rel = (load3At(a.velocity, first) + cross(spin_i, arm_i)) -
                     (load3At(a.velocity, second) + cross(spin_j, arm_j));
    const __m512d m_eff = _mm512_maskz_loadu_pd(tail, a.m_eff + k),
                  gn = _mm512_maskz_loadu_pd(tail, a.gn + k);
    const __m512d vn = dot(v_rel, n);
    __m512d fn = kn * overlap;
    fn = fn - gn * m_eff * vn;
    if (!a.tension) fn = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(fn, zero, _CMP_LT_OQ), fn, zero);
    const V3 vt = v_rel - vn * n;
    const Span3 span(left);
    const V3 s_old = load3(shear, span);
    V3 s = s_old;
    s = keepInPlane(s, n) + dt * vt;
    const V3 damping = (minus_gt * m_eff) * vt;
    V3 ft = minus_kt * s + damping;
    const __m512d cap = mu * _mm512_abs_pd(fn);
    const __m512d magnitude2 = dot(ft, ft);
    const __mmask8 sliding = _mm512_cmp_pd_mask(magnitude2, cap * cap, _CMP_GT_OQ);
    if (sliding != 0) {
      ft = blend(sliding, ft, (cap / _mm512_sqrt_pd(magnitude2)) * ft);
      if (a.kt > 0.0) {
        const V3 back = ft - damping;
        s = blend(sliding, s, {-back.x / kt, -back.y / kt, -back.z / kt});
      }
    }
    const V3 force = fn * n + ft;
    const V3 lever = cross(n, force - fn * n);
    V3 moment = {zero, zero, zero};
    if (Rolling) {
      double* rolling = a.rolling_spring + 3 * k;
      // rollingMoment (rolling_resistance.hpp), lane by lane.
      if (a.rolling_active) {
        const __m512d r_eff = ri * rj / reach;
        const V3 spin_rel = spin_i - spin_j;
        const V3 q_old = load3(rolling, span);
        V3 q = q_old;
        const V3 turn = cross(spin_rel, n);
        q = keepInPlane(q, n) + V3{r_eff * turn.x * dt, r_eff * turn.y * dt, r_eff * turn.z * dt};
        const __m512d kr = _mm512_set1_pd(a.kr);
        const __m512d rolling_cap = _mm512_set1_pd(a.eta_mu) * _mm512_abs_pd(fn);
        const __m512d force2 = kr * kr * dot(q, q);
        const __mmask8 capped = _mm512_cmp_pd_mask(force2, rolling_cap * rolling_cap, _CMP_GT_OQ);
        if (capped != 0) q = blend(capped, q, (rolling_cap / _mm512_sqrt_pd(force2)) * q);
        moment = (_mm512_set1_pd(-a.kr) * r_eff) * cross(n, q);
        const V3 q_out = zeroUnless(touch, q);
        store3(rolling, span, blend(write, q_old, q_out));
      }
      // All lanes: one not written holds a zero moment already (apart last time too).
      store3(a.rolling_moment + 3 * k, span, zeroUnless(touch, moment));
      if (clear != 0 && !a.rolling_active) {
        for (int c = 0; c < 3; ++c) scatter(rolling + c, clear, lane3, zero);
      }
    }
    addToParticles<Rolling>(a, touch, first, second, force, lever, moment);
    const V3 s_out = zeroUnless(touch, s), force_out = zeroUnless(touch, force),
             lever_out = zeroUnless(touch, lever);
    store3(shear, span, blend(write, s_old, s_out));
    // Results (and normal forces) of touching pairs when kept, and always those whose second
    // particle is another run's (which adds them); zeros for parted ones.
    const __mmask8 beyond = _mm256_cmp_epi32_mask(
        j, _mm256_set1_epi32(static_cast<std::int32_t>(a.second_below)), _MM_CMPINT_NLT);
    const __mmask8 result_write = a.keep ? write : clear | (write & beyond);
    if (a.keep || (write & beyond) != 0) {
      // Every pair of the block at once: a pair not written holds zeros already (apart
      // at its last computation too), or a result nobody reads (not kept, not beyond).
      store6(result, left, force_out, lever_out);
      _mm512_mask_storeu_pd(a.fn + k, result_write, _mm512_maskz_mov_pd(touch, fn));
    } else if (result_write != 0) {
      scatter(result, result_write, lane6, force_out.x);
      scatter(result + 1, result_write, lane6, force_out.y);
      scatter(result + 2, result_write, lane6, force_out.z);
      scatter(result + 3, result_write, lane6, lever_out.x);
      scatter(result + 4, result_write, lane6, lever_out.y);
      scatter(result + 5, result_write, lane6, lever_out.z);
      _mm512_mask_storeu_pd(a.fn + k, result_write, _mm512_maskz_mov_pd(touch, fn));
    }
    _mm512_mask_storeu_pd(a.overlap + k, write, _mm512_maskz_mov_pd(touch, overlap));
  }
}

}  // namespace

bool pairKernelAvailable() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}

void pairKernel(const PairKernelArrays& a, std::int64_t begin, std::int64_t end) {
  if (a.rolling) {
    run<true>(a, begin, end);
  } else {
    run<false>(a, begin, end);
  }
}

}  // namespace soilfabric::dem
