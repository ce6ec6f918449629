#pragma once
// Vectorised inner loops of WaveField::evaluate over blocks of kBlock points (private).

#include <cstddef>

namespace seaway::waves::detail {

// Points per block: the inner loops run over a block with a compile-time trip count.
inline constexpr int kBlock = 16;

// Per-component data in structure-of-arrays form.
struct KernelData {
  const double* amplitude;      // a_j
  const double* kx;             // k_j cos mu_j
  const double* ky;             // k_j sin mu_j
  const double* k;              // k_j
  const double* phase;          // omega_j t + eps_j for this call, reduced to [-pi, pi]
  const double* finiteScale;    // 1 / (1 + e^{-2 k_j h}) for finite-depth components
  const double* twoKh;          // 2 k_j h for finite-depth components
  const unsigned char* finite;  // 1 where the finite-depth factor differs from e^{kz}
  std::size_t count;
  double kMax = 0.0;  // the largest k_j
};

// eta[i] += sum_j a_j cos(theta_ij) over the components first <= j < last, in order, for the
// kBlock points (x[i], y[i]); when scratch is not null it receives cos(theta_ij) at
// scratch[j * kBlock + i]. One call over [0, n) from eta = 0 and two calls over [0, m) and
// [m, n) give the same bits (the same multiply-adds in the same order).
void elevationBlock(const KernelData& d, std::size_t first, std::size_t last, const double* x,
                    const double* y, double* eta, double* scratch);

// p[i] = sum_j a_j F_j(zs[i]) cos(theta_ij) from the cosines left in scratch by
// elevationBlock; zs already stretched and clamped so that k_j zs stays below 600.
void pressureBlock(const KernelData& d, const double* zs, const double* scratch, double* p);

}  // namespace seaway::waves::detail
