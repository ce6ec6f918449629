#pragma once
// One-sided wave spectra S(omega) (m^2 s / rad, omega in rad/s) and their moments
// m_n = integral_0^inf S(omega) omega^n d omega. Forms as in DNV-RP-C205 (2010) section 3.5.5
// and Lloyd (1989), as listed in tests/data/reference/wave_spectra_moments.csv.

#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "seaway/waves/wave_types.h"

namespace seaway::waves {

// A one-sided frequency spectrum of the sea surface elevation.
class Spectrum {
 public:
  virtual ~Spectrum() = default;
  // S(omega); zero for omega <= 0.
  virtual double density(double omega) const = 0;
  // Frequency of the spectral peak (rad/s).
  virtual double peakFrequency() const = 0;
  // The significant wave height the spectrum was built from (m).
  virtual double significantHeight() const = 0;
  // Short name for messages and output ("jonswap", ...).
  virtual std::string name() const = 0;
  virtual std::unique_ptr<Spectrum> clone() const = 0;
};

// ITTC two-parameter Bretschneider spectrum (Lloyd 1989, Seakeeping, ch. 4; Fossen's MSS
// waveSpectrum.m):
// S = A / omega^5 exp(-B / omega^4), A = 487 Hs^2 / T0^4, B = 1949 / T0^4, T0 the modal
// (peak) period. Its m0 = A / (4B) gives 4 sqrt(m0) = 2 sqrt(487 / 1949) Hs = 0.99974 Hs.
class BretschneiderSpectrum final : public Spectrum {
 public:
  // Throws InputError if hs <= 0 or modalPeriod <= 0.
  BretschneiderSpectrum(double hs, double modalPeriod);
  double density(double omega) const override;
  double peakFrequency() const override;
  double significantHeight() const override { return m_hs; }
  std::string name() const override { return "ittc"; }
  std::unique_ptr<Spectrum> clone() const override;
  double modalPeriod() const { return m_t0; }

 private:
  double m_hs;
  double m_t0;
  double m_a;
  double m_b;
};

// JONSWAP spectrum, DNV-RP-C205 (2010) section 3.5.5, normalised by 1 - 0.287 ln(gamma):
// S = (1 - 0.287 ln gamma) (5/16) Hs^2 wp^4 omega^-5 exp(-5/4 (wp/omega)^4)
//     gamma^exp(-(omega - wp)^2 / (2 sigma^2 wp^2)), sigma = sigmaA (omega <= wp) or sigmaB.
class JonswapSpectrum final : public Spectrum {
 public:
  // Throws InputError if hs <= 0, peakFrequency <= 0, gamma outside [1, 10] or a sigma <= 0.
  JonswapSpectrum(double hs, double peakFrequency, double gamma, double sigmaA = 0.07,
                  double sigmaB = 0.09);
  double density(double omega) const override;
  double peakFrequency() const override { return m_wp; }
  double significantHeight() const override { return m_hs; }
  std::string name() const override { return "jonswap"; }
  std::unique_ptr<Spectrum> clone() const override;
  double gamma() const { return m_gamma; }

 private:
  double m_hs;
  double m_wp;
  double m_gamma;
  double m_sigmaA;
  double m_sigmaB;
  double m_scale;
};

// Pierson-Moskowitz spectrum in the DNV-RP-C205 (2010) section 3.5.5 form:
// S = (5/16) Hs^2 wp^4 omega^-5 exp(-5/4 (wp/omega)^4), wp = 2 pi / Tp (JONSWAP, gamma = 1).
class PiersonMoskowitzSpectrum final : public Spectrum {
 public:
  // Throws InputError if hs <= 0 or peakPeriod <= 0.
  PiersonMoskowitzSpectrum(double hs, double peakPeriod);
  double density(double omega) const override;
  double peakFrequency() const override { return m_wp; }
  double significantHeight() const override { return m_hs; }
  std::string name() const override { return "pierson-moskowitz"; }
  std::unique_ptr<Spectrum> clone() const override;

 private:
  double m_hs;
  double m_wp;
};

// Builds a spectrum of the given type from Hs, the peak period Tp (the modal period T0 for
// ITTC) and gamma (JONSWAP only). Throws InputError as the constructors.
std::unique_ptr<Spectrum> makeSpectrum(SpectrumType type, double hs, double tp, double gamma = 3.3);

// Integral of S(omega) omega^n over [omega0, omega1] (omega1 may be infinite), by adaptive
// Gauss-Kronrod quadrature split at the peak, to a relative accuracy of about 1e-12.
// Throws InputError if n < 0, omega0 < 0, omega0 > omega1, or the integral diverges
// (n >= 4 with an infinite upper limit: the omega^-5 tails make m4 diverge).
double spectralIntegral(const Spectrum& s, int n, double omega0, double omega1);

// Spectral moment m_n = integral_0^omegaMax S omega^n d omega.
inline double spectralMoment(const Spectrum& s, int n,
                             double omegaMax = std::numeric_limits<double>::infinity()) {
  return spectralIntegral(s, n, 0.0, omegaMax);
}

// Frequencies (lo, hi) that cut off the tails: integral_0^lo S = integral_hi^inf S =
// tailFraction m0. Throws InputError unless 0 < tailFraction < 0.5.
std::pair<double, double> spectrumRange(const Spectrum& s, double tailFraction);

// Sea-state parameters from moments: Hm0 = 4 sqrt(m0), T1 = 2 pi m0 / m1 (mean period),
// Tz = 2 pi sqrt(m0 / m2) (mean zero up-crossing period).
double significantHeightFromMoments(double m0);
double meanPeriodFromMoments(double m0, double m1);
double zeroCrossingPeriodFromMoments(double m0, double m2);

}  // namespace seaway::waves
