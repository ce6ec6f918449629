// Operability's parts that need no ship: the peak period of a spectrum shape for a given mean
// zero-up-crossing period against the closed form of the Pierson-Moskowitz spectrum
// (S ~ w^-5 exp(-1.25 (wp / w)^4): m_n ~ Gamma((4 - n) / 4), so Tz / Tp = (1.25 pi)^(-1/4)),
// and the scatter diagram reader against damaged files.

#include <unistd.h>

#include <string>
#include "seaway/analysis/operability.h"

#include <cmath>
#include <filesystem>

#include "seaway/error.h"
#include "seaway/waves/spectrum.h"
#include "seaway_test.h"

namespace seaway::analysis {
namespace {

namespace fs = std::filesystem;

TEST(Operability, PeakPeriodOfAZeroCrossingPeriod) {
  const double ratio = std::pow(1.25 * std::acos(-1.0), 0.25);
  for (const double tz : {4.5, 8.0, 13.5})
    EXPECT_REL_NEAR(peakPeriodForTz(waves::SpectrumType::kPiersonMoskowitz, 3.3, tz), tz * ratio,
                    1e-8);
  // JONSWAP: the spectrum at that peak period has that Tz.
  const double tp = peakPeriodForTz(waves::SpectrumType::kJonswap, 3.3, 8.0);
  const auto s = waves::makeSpectrum(waves::SpectrumType::kJonswap, 2.0, tp, 3.3);
  EXPECT_REL_NEAR(2.0 * std::acos(-1.0) *
                      std::sqrt(waves::spectralMoment(*s, 0) / waves::spectralMoment(*s, 2)),
                  8.0, 1e-8);
  EXPECT_THROW(peakPeriodForTz(waves::SpectrumType::kJonswap, 3.3, 0.0), InputError);
}

TEST(Operability, ScatterDiagramsAreReadOrRefusedNamingTheLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_scatter_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path good = dir / "good.csv";
  test::writeText(good, "# a made-up table\nhs_m\\tz_s,6,8,10\n1,10,20,10\n3,5,30,15\n5,0,5,5\n");
  const ScatterDiagram s = readScatterDiagram(good.string());
  ASSERT_EQ(s.hs.size(), 3u);
  ASSERT_EQ(s.tz.size(), 3u);
  EXPECT_DOUBLE_EQ(s.p[1][1], 0.3);
  const struct {
    const char* text;
    int line;
  } bad[] = {
      {"hs_m,6,8\n1,1,1\n", 1},               // not the header
      {"hs_m\\tz_s,8,6\n1,1,1\n", 1},         // Tz not increasing
      {"hs_m\\tz_s,6,8\n1,1,-1\n", 2},        // a negative probability
      {"hs_m\\tz_s,6,8\n1,1\n", 2},           // a value missing
      {"hs_m\\tz_s,6,8\n3,1,1\n1,1,1\n", 3},  // Hs not increasing
      {"hs_m\\tz_s,6,8\n1,1,1x\n", 2},        // not a number
      {"hs_m\\tz_s,6,8\n1,0,0\n", 0},         // no probability
  };
  for (const auto& b : bad) {
    const fs::path p = dir / "bad.csv";
    test::writeText(p, b.text);
    try {
      readScatterDiagram(p.string());
      ADD_FAILURE() << "accepted: " << b.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), p.string()) << b.text;
      EXPECT_EQ(e.line(), b.line) << b.text << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace seaway::analysis
