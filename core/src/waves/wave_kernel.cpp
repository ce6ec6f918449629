// Vectorised wave kernels. The loops are written so that the compiler vectorises them over
// the points of a block, with branch-free polynomial cosine and exponential (the libm calls
// do not vectorise, and Eigen 3.4 has no SIMD double cosine). Multiply-adds are contracted
// into FMA where the target has it; on GCC for x86-64 each kernel is also compiled for
// AVX-512 and AVX2 and the best is chosen at load time (function multi-versioning).

#include "wave_kernel.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__clang__)
#pragma clang fp contract(fast)
#elif defined(__GNUC__)
#pragma GCC push_options
#pragma GCC optimize("fp-contract=fast")
#endif

// Not under the sanitizers: the clones' ifunc resolver runs while the dynamic loader relocates
// the program, before a sanitizer's runtime is up, and its instrumented entry crashed every
// ThreadSanitizer binary at start-up (bootstrap.sh tsan).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(__SANITIZE_THREAD__) && !defined(__SANITIZE_ADDRESS__)
#define SEAWAY_WAVE_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SEAWAY_WAVE_CLONES
#endif

namespace seaway::waves::detail {

namespace {

// 1.5 * 2^52: adding it rounds a double of magnitude below 2^51 to an integer, which then
// sits in the low bits of the mantissa.
constexpr double kRoundMagic = 6755399441055744.0;

// cos(x) for |x| < 2^50: x = q pi + r with |r| <= pi / 2 (Cody-Waite reduction with pi split
// into three parts, as in Cephes sin.c), cos x = (-1)^q cos r, and cos r a degree-8
// polynomial in r^2 (Chebyshev interpolant of cos(sqrt u) on [0, (pi/2)^2], maximum error
// 2e-15).
[[gnu::always_inline]] inline double polyCos(double x) {
  const double v = x * 0.318309886183790671537767526745 + kRoundMagic;
  const double q = v - kRoundMagic;
  const std::int64_t qBits = std::bit_cast<std::int64_t>(v);
  double r = x - q * 3.14159250259399414062;
  r = r - q * 1.509957883172319270672e-7;
  r = r - q * 1.07806057163162381058e-14;
  const double u = r * r;
  double c = 6.6203681545715292e-14;
  c = c * u - 1.1653644458472188e-11;
  c = c * u + 2.0883885703241139e-09;
  c = c * u - 2.7557462457560734e-07;
  c = c * u + 2.4801588890609781e-05;
  c = c * u - 0.0013888888898480509;
  c = c * u + 0.041666666666952339;
  c = c * u - 0.50000000000003142;
  c = c * u + 1.0000000000000002;
  // Flip the sign bit when q is odd (the low mantissa bit of v).
  return std::bit_cast<double>(std::bit_cast<std::int64_t>(c) ^ (qBits << 63));
}

// e^x for x <= 700 (smaller x are clamped to -700, where e^x ~ 1e-304): x = n ln2 + r with
// |r| <= ln2 / 2 (ln2 split in two, Cephes exp.c), e^r a degree-10 polynomial (Chebyshev
// interpolant, maximum relative error 2.5e-15), 2^n built in the exponent bits.
// Clamped is false where the caller knows x > -700 (the clamp would leave x as it is).
template <bool Clamped = true>
[[gnu::always_inline]] inline double polyExp(double x) {
  if constexpr (Clamped) {
    // max(x, -700) without a compare, which keeps the loop vectorisable: exact when x > -700.
    const double y = x + 700.0;
    x = x - 0.5 * (y - std::fabs(y));
  }
  constexpr double kMagicBiased = kRoundMagic + 1023.0;
  const double v = x * 1.44269504088896340735992468100 + kMagicBiased;
  const double n = v - kMagicBiased;
  double r = x - n * 6.93145751953125e-1;
  r = r - n * 1.42860682030941723212e-6;
  double p = 2.6906700100864692e-07;
  p = p * r + 2.7621754671537107e-06;
  p = p * r + 2.4803409707380404e-05;
  p = p * r + 0.00019841216558440919;
  p = p * r + 0.0013888887277962757;
  p = p * r + 0.0083333333476696345;
  p = p * r + 0.041666666671600246;
  p = p * r + 0.16666666666668886;
  p = p * r + 0.49999999999997224;
  p = p * r + 0.99999999999999711;
  p = p * r + 1.0000000000000002;
  // The low 11 bits of v hold n + 1023, the biased exponent of 2^n.
  return p * std::bit_cast<double>(std::bit_cast<std::int64_t>(v) << 52);
}

}  // namespace

SEAWAY_WAVE_CLONES
void elevationBlock(const KernelData& d, std::size_t first, std::size_t last,
                    const double* __restrict x, const double* __restrict y, double* __restrict eta,
                    double* __restrict scratch) {
  double acc[kBlock];
  for (int i = 0; i < kBlock; ++i) {
    acc[i] = eta[i];
  }
  for (std::size_t j = first; j < last; ++j) {
    const double a = d.amplitude[j];
    const double kx = d.kx[j];
    const double ky = d.ky[j];
    const double ph = d.phase[j];
    // theta = omega t + eps - k (x cos mu + y sin mu), one cosine per point and component.
    if (scratch != nullptr) {
      double* __restrict c = scratch + j * kBlock;
      for (int i = 0; i < kBlock; ++i) {
        const double cs = polyCos(ph - (kx * x[i] + ky * y[i]));
        c[i] = cs;
        acc[i] += a * cs;
      }
    } else {
      for (int i = 0; i < kBlock; ++i) {
        acc[i] += a * polyCos(ph - (kx * x[i] + ky * y[i]));
      }
    }
  }
  for (int i = 0; i < kBlock; ++i) {
    eta[i] = acc[i];
  }
}

SEAWAY_WAVE_CLONES
void pressureBlock(const KernelData& d, const double* __restrict zs,
                   const double* __restrict scratch, double* __restrict p) {
  double acc[kBlock] = {};
  // e^{k zs} needs its clamp only where k_max zs reaches -700 (deep points in short waves).
  double zsMin = zs[0];
  for (int i = 1; i < kBlock; ++i) {
    zsMin = std::min(zsMin, zs[i]);
  }
  const bool unclamped = d.kMax * zsMin > -700.0;
  for (std::size_t j = 0; j < d.count; ++j) {
    const double a = d.amplitude[j];
    const double k = d.k[j];
    const double* __restrict c = scratch + j * kBlock;
    if (d.finite[j] == 0) {
      // Deep water (or kh > 36): F = e^{k zs}; no clamp where every k zs > -700.
      if (unclamped) {
        for (int i = 0; i < kBlock; ++i) {
          acc[i] += a * polyExp<false>(k * zs[i]) * c[i];
        }
      } else {
        for (int i = 0; i < kBlock; ++i) {
          acc[i] += a * polyExp(k * zs[i]) * c[i];
        }
      }
    } else {
      // F = cosh(k(zs + h)) / cosh(kh) = (e^{k zs} + e^{-k zs - 2kh}) / (1 + e^{-2kh}), both
      // exponents <= 0 for -h <= zs <= 0.
      const double s = a * d.finiteScale[j];
      const double t = d.twoKh[j];
      for (int i = 0; i < kBlock; ++i) {
        const double kz = k * zs[i];
        acc[i] += s * (polyExp(kz) + polyExp(-kz - t)) * c[i];
      }
    }
  }
  for (int i = 0; i < kBlock; ++i) {
    p[i] = acc[i];
  }
}

}  // namespace seaway::waves::detail

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif
