// Spectral moments of the ITTC/Bretschneider, JONSWAP (DNV) and Pierson-Moskowitz spectra
// against tests/data/reference/wave_spectra_moments.csv, whose header gives the source:
// "Spectral moments m_n=int S(w) w^n dw, w in rad/s. Formulas (as listed in MSS
// LIBRARY/environment/waveSpectrum.m, refs Lloyd 1989, DNV-RP-C205)".
//
// The tabulated m0, m1 and m2 are integrals over 0 < omega <= 8 rad/s, like m4_trunc8 (they
// equal the closed forms less the tail above 8 rad/s: ITTC Hs = 1 m, T0 = 8 s has closed-form
// m2 = 0.07638 and the table 0.07545, the truncated integral 0.0754474), so every moment is
// integrated to 8 rad/s here. Tolerance 0.1 % on every column of every row.

#include <cmath>
#include <memory>

#include "seaway/frames.h"
#include "seaway/waves/spectrum.h"
#include "seaway_test.h"

namespace seaway::waves {
namespace {

constexpr double kOmegaTop = 8.0;
constexpr double kTolerance = 1e-3;

void checkRow(const Spectrum& s, const test::CsvTable& t, std::size_t row) {
  const double m0 = spectralMoment(s, 0, kOmegaTop);
  const double m1 = spectralMoment(s, 1, kOmegaTop);
  const double m2 = spectralMoment(s, 2, kOmegaTop);
  const double m4 = spectralMoment(s, 4, kOmegaTop);
  const double tp = t.number(row, "Tp_s");
  const double t1 = meanPeriodFromMoments(m0, m1);
  const double tz = zeroCrossingPeriodFromMoments(m0, m2);
  EXPECT_REL_NEAR(m0, t.number(row, "m0"), kTolerance);
  EXPECT_REL_NEAR(m1, t.number(row, "m1"), kTolerance);
  EXPECT_REL_NEAR(m2, t.number(row, "m2"), kTolerance);
  EXPECT_REL_NEAR(m4, t.number(row, "m4_trunc8"), kTolerance);
  EXPECT_REL_NEAR(significantHeightFromMoments(m0), t.number(row, "Hm0=4sqrt(m0)"), kTolerance);
  EXPECT_REL_NEAR(t1, t.number(row, "T1_s"), kTolerance);
  EXPECT_REL_NEAR(tz, t.number(row, "Tz_s"), kTolerance);
  EXPECT_REL_NEAR(tp / t1, t.number(row, "Tp_over_T1"), kTolerance);
  EXPECT_REL_NEAR(tp / tz, t.number(row, "Tp_over_Tz"), kTolerance);
}

TEST(WaveSpectraMoments, EveryReferenceRow) {
  const test::CsvTable t = test::readCsv(test::dataPath("reference/wave_spectra_moments.csv"));
  ASSERT_EQ(t.rows.size(), 16U);
  int ittc = 0;
  int jonswap = 0;
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    SCOPED_TRACE("row " + std::to_string(row + 1));
    const std::string name = t.text(row, "spectrum");
    const double hs = t.number(row, "Hs_m");
    const double tp = t.number(row, "Tp_s");
    if (name == "ITTC_Bretschneider") {
      // The ITTC spectrum takes the modal period T0, tabulated as Tp.
      checkRow(BretschneiderSpectrum(hs, tp), t, row);
      ++ittc;
    } else if (name == "JONSWAP_DNV") {
      const double gamma = t.number(row, "gamma");
      checkRow(JonswapSpectrum(hs, 2.0 * kPi / tp, gamma), t, row);
      // Pierson-Moskowitz is the gamma = 1 JONSWAP of DNV-RP-C205.
      if (gamma == 1.0) {
        checkRow(PiersonMoskowitzSpectrum(hs, tp), t, row);
      }
      ++jonswap;
    } else {
      ADD_FAILURE() << "unknown spectrum " << name;
    }
  }
  EXPECT_EQ(ittc, 4);
  EXPECT_EQ(jonswap, 12);
}

}  // namespace
}  // namespace seaway::waves
