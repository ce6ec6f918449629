#pragma once
// Irregular seas synthesised from a spectrum: long-crested, or short-crested with a
// spreading function, as a sum of linear components with seeded random phases.
//
// Frequencies: the spectrum is cut where each tail holds tailFraction of m0 (spectrumRange)
// and the range [lo, hi] is split into N bands. Each band gets one component whose
// amplitude is a_j = sqrt(2 S_j d omega_j), with S_j d omega_j taken as the band's exact
// energy integral (equal to S(omega_j) d omega_j to first order in the band width, and the
// total variance is then exact). The default kEqualWidthRandom draws the frequency uniformly
// inside each equal-width band, so the frequencies have no common divisor and the record does
// not repeat after 2 pi / d omega as a grid of band centres (kEqualWidthCentred) does;
// kEqualEnergyRandom uses bands of equal energy and draws the frequency from S inside the
// band (a random offset in cumulative energy), which resolves the peak with fewer components.
// repetitionTime() checks a component set against a run duration.
//
// Directions (mu, from the earth x axis): long-crested seas travel at meanDirection. With
// spreading, kSingleSummation gives each frequency one direction drawn from D: the N
// directions are stratified (one inverse-CDF draw in each of N equal-probability strata,
// the strata shuffled over the frequencies), the standard single-summation model that
// avoids the spatial phase locking of repeated frequencies; N components in all.
// kDoubleSummation puts every frequency at M directions, one drawn from D inside each of M
// equal-width direction bins, with amplitude sqrt(2 S d omega D d theta) from the band and
// bin integrals and independent phases; N x M components in all (bins holding less than
// tailFraction of the probability are left out).
//
// Random numbers: std::mt19937_64 seeded with `seed`, mapped to [0, 1) as (r >> 11) 2^-53
// so that the same seed gives the same sea on every platform. Drawn in this order: the shuffle
// of the direction strata (single summation with spreading), then per frequency band the
// frequency offset and, per direction, the direction draw and the phase.

#include <cstdint>
#include <limits>
#include <vector>

#include "seaway/waves/spectrum.h"
#include "seaway/waves/spreading.h"
#include "seaway/waves/wave_field.h"

namespace seaway::waves {

struct IrregularSeaParams {
  int componentCount = 100;    // N, frequency bands
  int directionCount = 1;      // M, direction bins (double summation only)
  double meanDirection = kPi;  // mu_0, mean propagation direction from the earth x axis (rad)
  Spreading spreading;         // long-crested by default
  DirectionalMethod directionalMethod = DirectionalMethod::kSingleSummation;
  FrequencyDiscretisation discretisation = FrequencyDiscretisation::kEqualWidthRandom;
  std::uint64_t seed = 1;
  double tailFraction = 1e-4;  // energy left out in each spectral tail (fraction of m0)
};

// The components of an irregular sea (waveNumber left 0: WaveField fills it).
// Throws InputError if componentCount < 1, directionCount < 1, tailFraction not in (0, 0.5)
// or meanDirection is not finite.
std::vector<WaveComponent> discretiseSpectrum(const Spectrum& spectrum,
                                              const IrregularSeaParams& params);

// A wave field of the discretised spectrum.
WaveField makeIrregularSea(const Spectrum& spectrum, const IrregularSeaParams& params,
                           const WaveFieldOptions& options = {});

// When a component set repeats in time. The normalised autocorrelation of the elevation at a
// point is R(tau) = sum_j P_j cos(omega_j tau) / sum_j P_j with P_j = a_j^2 / 2 (components
// of equal frequency merged); its envelope |sum_j P_j e^{i omega_j tau}| / sum_j P_j is 1 at
// tau = 0, decays over the correlation time, and returns to 1 when the record repeats (at
// 2 pi / d omega for a frequency grid of spacing d omega). Returns the first tau after the
// envelope has fallen below 0.5 at which it is back above kRepeatCorrelation (0.9), scanned
// with steps of 2 pi / (16 (omega_max - omega_min)); +infinity when that does not happen up to
// horizon (a horizon shorter than the correlation time included), 0 for a single frequency
// (a regular wave repeats every period).
inline constexpr double kRepeatCorrelation = 0.9;
double repetitionTime(const std::vector<WaveComponent>& components, double horizon);

// True when the components repeat within duration (repetitionTime <= duration).
bool repeatsWithin(const std::vector<WaveComponent>& components, double duration);

}  // namespace seaway::waves
