#pragma once
// Impulse response functions: the link from frequency-domain radiation coefficients to the
// time domain (Cummins 1962; Ogilvie 1964). The radiation force on a body moving with
// velocity v(t) is
//   F(t) = -A_inf vdot(t) - int_0^t K(tau) v(t - tau) dtau,
// with the retardation function
//   K(t) = (2 / pi) int_0^inf B(omega) cos(omega t) domega,
// and, conversely (Ogilvie's relations),
//   B(omega) = int_0^inf K(t) cos(omega t) dt,
//   A(omega) = A_inf - (1 / omega) int_0^inf K(t) sin(omega t) dt.
//
// B is taken piecewise linear through the solved frequencies, from B(0) = 0 (infinite depth),
// continued past the last frequency omega_N by the tail B(omega_N) (omega_N / omega)^p (p per
// mode: the log-slope of the diagonal term at omega_N, at least tailPower, for its column) up to
// tailFactor * omega_N, and the integral of each linear piece against cos(omega t) is exact,
// so no frequency grid of the FFT's kind is needed. K is truncated at a duration where it has
// decayed (or the frequency spacing stops resolving it: t < 2 pi / d omega).

#include <optional>
#include <vector>

#include "seaway/frames.h"
#include "seaway/hydro/wamit.h"

namespace seaway::hydro {

struct ImpulseResponseOptions {
  // Truncation time Tc (s); 0 picks the time after which |K_ii| stays below `tolerance` of its
  // peak for every diagonal term, capped at the resolvable 2 pi / max(d omega).
  double duration = 0.0;
  double tolerance = 0.005;
  // Sampling interval of K (s); 0 picks min(pi / (4 omega_tail), Tc / 2000).
  double dt = 0.0;
  // Tail of B past the last frequency: B_N (omega_N / omega)^p with p, per column j, the
  // log-slope of B_jj at the last two frequencies, but at least tailPower.
  double tailPower = 2.0;
  double tailFactor = 8.0;
  // A_inf for the time domain: Ogilvie's (consistent with the kernel and A(omega) over the
  // band, whatever the tail of B) unless the direct omega -> infinity solve is preferred.
  bool preferDirectInfinite = false;
  // The tail's decay power per term instead of the log-slopes (impulseResponseOfPart gives a
  // part the whole's, so that the parts' responses sum to the whole's).
  std::optional<Mat6> tailPowers;
};

struct ImpulseResponse {
  double dt = 0.0;                // sampling interval of K
  std::vector<Mat6> kernel;       // K(j dt), j = 0..n-1 (N s / m and consistent units)
  Mat6 addedMassInfinite;         // the A_inf used (Ogilvie's unless direct is preferred)
  Mat6 addedMassInfiniteOgilvie;  // A(omega) + (1/omega) int K sin, averaged over the band
  Mat6 addedMassInfiniteSpread;   // largest deviation of one frequency's estimate from it
  std::optional<Mat6> addedMassInfiniteDirect;
  double omegaMin = 0.0, omegaMax = 0.0;  // the solved band
  Mat6 tailPowers = Mat6::Zero();         // the decay powers of B's tail used

  double duration() const { return kernel.empty() ? 0.0 : dt * double(kernel.size() - 1); }
  // K(t) by linear interpolation (0 beyond the truncation).
  Mat6 at(double t) const;
};

// K(t) sampled at `times` from damping given at ascending `omegas` (the exact transform of the
// piecewise-linear-plus-tail B described above).
std::vector<Mat6> retardationFunction(const std::vector<double>& omegas,
                                      const std::vector<Mat6>& damping,
                                      const std::vector<double>& times,
                                      const ImpulseResponseOptions& options = {});

// The impulse response of a coefficient database (needs at least three frequencies).
ImpulseResponse impulseResponse(const CoefficientDatabase& db,
                                const ImpulseResponseOptions& options = {});

// The impulse response of a part of a body (the coefficients of the pressure on part of its
// hull, on the whole's frequencies) by the same transform as the whole's: its sampling, its
// truncation and its tail powers, so that the parts' kernels and Ogilvie's A_inf sum to the
// whole's (every step is linear in B and A then).
ImpulseResponse impulseResponseOfPart(const CoefficientDatabase& part, const ImpulseResponse& whole,
                                      const ImpulseResponseOptions& options = {});

// int_t^Tc K(s) ds of the truncated, piecewise-linear K at each of `times` (0 beyond Tc).
std::vector<Mat6> kernelTailIntegrals(const ImpulseResponse& irf, const std::vector<double>& times);

// The transform of retardationFunction as weights, for a scalar damping b given at `omegas`
// with the tail b_N (omega_N / omega)^power: K(times[m]) = sum_n W(m, n) b_n (the same nodes
// and pieces). Linear in b, so the panels' pressure kernels (hydro/panel_pressure.h) come from
// it at the cost of a matrix product.
Eigen::MatrixXd retardationWeights(const std::vector<double>& omegas,
                                   const std::vector<double>& times, double power,
                                   const ImpulseResponseOptions& options = {});

// Weights s_l of the sine transform of a kernel sampled at l dt, l = 0..samples-1, piecewise
// linear between: int_0^{(samples-1) dt} K(t) sin(omega t) dt = sum_l s_l K(l dt), as
// addedMassFromKernel and Ogilvie's A_inf take it.
Eigen::VectorXd kernelSineWeights(std::size_t samples, double dt, double omega);

// Back transforms of the truncated, sampled K (K piecewise linear in t, integrated exactly).
Mat6 dampingFromKernel(const ImpulseResponse& irf, double omega);
Mat6 addedMassFromKernel(const ImpulseResponse& irf, double omega);

}  // namespace seaway::hydro
