#include "mutual_tangents_2d.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define CSPACE_HAVE_AVX2_KERNEL 1
#endif

namespace cspace::planner::internal {
namespace {

// Tangent(c, d) is sign(u_c x (d - c)) * sign(v_c x (d - c)) >= 0, and
// Tangent(d, c) the same with d's u, v and c - d, whose rounded coordinates
// are those of d - c negated (the product of the two signs drops the minus).
// orient2d's filter decides the sign of l - r when |l - r| exceeds
// (3 + 16 eps) eps (|l| + |r|) for the rounded products l, r, with |l| + |r|
// away from underflow and overflow.
constexpr double kBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
constexpr double kTiny = 0x1p-900, kHuge = 0x1p+1000;

std::uint8_t CodeOf(const CornerColumns& k, std::size_t j, const double c[6]) {
  const double dx = k.x[j] - c[0], dy = k.y[j] - c[1];
  const double l[4] = {c[2] * dy, c[4] * dy, k.ux[j] * dy, k.vx[j] * dy};
  const double r[4] = {c[3] * dx, c[5] * dx, k.uy[j] * dx, k.vy[j] * dx};
  for (int m = 0; m < 4; ++m) {
    const double size = std::fabs(l[m]) + std::fabs(r[m]);
    if (!(std::fabs(l[m] - r[m]) > kBound * size && size > kTiny && size < kHuge)) {
      return kUndecided;
    }
  }
  const bool mutual = (l[0] > r[0]) == (l[1] > r[1]) && (l[2] > r[2]) == (l[3] > r[3]);
  return mutual && k.usable[j] != 0 ? kMutual : kNotMutual;
}

#if defined(CSPACE_HAVE_AVX2_KERNEL)
#define CSPACE_AVX2 __attribute__((target("avx2"), always_inline)) inline

CSPACE_AVX2 __m256d Decided4(__m256d l, __m256d r) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d size = _mm256_add_pd(_mm256_andnot_pd(sign, l), _mm256_andnot_pd(sign, r));
  const __m256d det = _mm256_andnot_pd(sign, _mm256_sub_pd(l, r));
  const __m256d fits = _mm256_and_pd(_mm256_cmp_pd(size, _mm256_set1_pd(kTiny), _CMP_GT_OQ),
                                     _mm256_cmp_pd(size, _mm256_set1_pd(kHuge), _CMP_LT_OQ));
  return _mm256_and_pd(_mm256_cmp_pd(det, _mm256_mul_pd(_mm256_set1_pd(kBound), size), _CMP_GT_OQ),
                       fits);
}

// All ones where l > r for both pairs or for neither.
CSPACE_AVX2 __m256d Same4(__m256d l1, __m256d r1, __m256d l2, __m256d r2) {
  return _mm256_xor_pd(_mm256_cmp_pd(l1, r1, _CMP_GT_OQ), _mm256_cmp_pd(l2, r2, _CMP_LE_OQ));
}

// Four corners at a time (AVX2, no FMA: each product is rounded on its own,
// as the filter's bound assumes); from corner j on, returns where it stopped.
__attribute__((target("avx2"))) std::size_t CodesFourLanes(const CornerColumns& k,
                                                           const double at[6], std::size_t j,
                                                           std::uint8_t* code) {
  const __m256d cx = _mm256_set1_pd(at[0]), cy = _mm256_set1_pd(at[1]);
  const __m256d cux = _mm256_set1_pd(at[2]), cuy = _mm256_set1_pd(at[3]);
  const __m256d cvx = _mm256_set1_pd(at[4]), cvy = _mm256_set1_pd(at[5]);
  for (; j + 4 <= k.n; j += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(k.x + j), cx);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(k.y + j), cy);
    const __m256d l1 = _mm256_mul_pd(cux, dy), r1 = _mm256_mul_pd(cuy, dx);
    const __m256d l2 = _mm256_mul_pd(cvx, dy), r2 = _mm256_mul_pd(cvy, dx);
    const __m256d l3 = _mm256_mul_pd(_mm256_loadu_pd(k.ux + j), dy);
    const __m256d r3 = _mm256_mul_pd(_mm256_loadu_pd(k.uy + j), dx);
    const __m256d l4 = _mm256_mul_pd(_mm256_loadu_pd(k.vx + j), dy);
    const __m256d r4 = _mm256_mul_pd(_mm256_loadu_pd(k.vy + j), dx);
    const __m256d all = _mm256_and_pd(_mm256_and_pd(Decided4(l1, r1), Decided4(l2, r2)),
                                      _mm256_and_pd(Decided4(l3, r3), Decided4(l4, r4)));
    const __m256d mutual = _mm256_and_pd(Same4(l1, r1, l2, r2), Same4(l3, r3, l4, r4));
    const int d = _mm256_movemask_pd(all), m = _mm256_movemask_pd(mutual);
    for (int lane = 0; lane < 4; ++lane) {
      const int usable = k.usable[j + lane] != 0;
      const int is_decided = (d >> lane) & 1, is_mutual = (m >> lane) & 1 & usable;
      code[j + lane] = static_cast<std::uint8_t>(2 - is_decided * (2 - is_mutual));
    }
  }
  return j;
}
#undef CSPACE_AVX2
#endif

// Two corners at a time (SSE2, on every x86-64); from corner j on.
std::size_t CodesTwoLanes(const CornerColumns& k, const double at[6], std::size_t j,
                          std::uint8_t* code) {
#if defined(__SSE2__)
  const __m128d cx = _mm_set1_pd(at[0]), cy = _mm_set1_pd(at[1]);
  const __m128d cux = _mm_set1_pd(at[2]), cuy = _mm_set1_pd(at[3]);
  const __m128d cvx = _mm_set1_pd(at[4]), cvy = _mm_set1_pd(at[5]);
  const __m128d sign = _mm_set1_pd(-0.0), bound = _mm_set1_pd(kBound);
  const __m128d tiny = _mm_set1_pd(kTiny), huge = _mm_set1_pd(kHuge);
  auto decided = [&](__m128d l, __m128d r) {
    const __m128d size = _mm_add_pd(_mm_andnot_pd(sign, l), _mm_andnot_pd(sign, r));
    const __m128d det = _mm_andnot_pd(sign, _mm_sub_pd(l, r));
    return _mm_and_pd(_mm_cmpgt_pd(det, _mm_mul_pd(bound, size)),
                      _mm_and_pd(_mm_cmpgt_pd(size, tiny), _mm_cmplt_pd(size, huge)));
  };
  // All ones where l > r for both pairs or for neither.
  auto same = [](__m128d l1, __m128d r1, __m128d l2, __m128d r2) {
    return _mm_xor_pd(_mm_cmpgt_pd(l1, r1), _mm_cmple_pd(l2, r2));
  };
  for (; j + 2 <= k.n; j += 2) {
    const __m128d dx = _mm_sub_pd(_mm_loadu_pd(k.x + j), cx);
    const __m128d dy = _mm_sub_pd(_mm_loadu_pd(k.y + j), cy);
    const __m128d l1 = _mm_mul_pd(cux, dy), r1 = _mm_mul_pd(cuy, dx);
    const __m128d l2 = _mm_mul_pd(cvx, dy), r2 = _mm_mul_pd(cvy, dx);
    const __m128d l3 = _mm_mul_pd(_mm_loadu_pd(k.ux + j), dy);
    const __m128d r3 = _mm_mul_pd(_mm_loadu_pd(k.uy + j), dx);
    const __m128d l4 = _mm_mul_pd(_mm_loadu_pd(k.vx + j), dy);
    const __m128d r4 = _mm_mul_pd(_mm_loadu_pd(k.vy + j), dx);
    const __m128d all = _mm_and_pd(_mm_and_pd(decided(l1, r1), decided(l2, r2)),
                                   _mm_and_pd(decided(l3, r3), decided(l4, r4)));
    const __m128d mutual = _mm_and_pd(same(l1, r1, l2, r2), same(l3, r3, l4, r4));
    const int d = _mm_movemask_pd(all), m = _mm_movemask_pd(mutual);
    for (int lane = 0; lane < 2; ++lane) {
      const int usable = k.usable[j + lane] != 0;
      const int is_decided = (d >> lane) & 1, is_mutual = (m >> lane) & 1 & usable;
      code[j + lane] = static_cast<std::uint8_t>(2 - is_decided * (2 - is_mutual));
    }
  }
#else
  (void)k, (void)at, (void)code;
#endif
  return j;
}

}  // namespace

Lanes WidestLanes() {
#if defined(CSPACE_HAVE_AVX2_KERNEL)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return Lanes::kFour;
#endif
#if defined(__SSE2__)
  return Lanes::kTwo;
#else
  return Lanes::kOne;
#endif
}

void MutualTangentCodes(const CornerColumns& k, std::size_t c, std::uint8_t* code, Lanes lanes) {
  const double at[6] = {k.x[c], k.y[c], k.ux[c], k.uy[c], k.vx[c], k.vy[c]};
  lanes = std::min(lanes, WidestLanes());
  std::size_t j = 0;
#if defined(CSPACE_HAVE_AVX2_KERNEL)
  if (lanes == Lanes::kFour) j = CodesFourLanes(k, at, j, code);
#endif
  if (lanes != Lanes::kOne) j = CodesTwoLanes(k, at, j, code);
  for (; j < k.n; ++j) code[j] = CodeOf(k, j, at);
}

}  // namespace cspace::planner::internal
