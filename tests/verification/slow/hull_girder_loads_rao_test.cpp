// Hull-girder loads of the time domain against the load RAOs of the frequency domain (the
// S175 sample resources/cases/s175_loads.yaml, zero speed, head seas): at small amplitude the
// body-nonlinear run's steady vertical bending and shear amidships against `seaway rao
// --loads` of the same panels within 3 % (a consistency check of two of our own outputs; the
// loads themselves are verified in tests/verification/load_raos_test.cpp and by the closure),
// and at large amplitude the sagging moment larger than the hogging one (the bow flare's
// nonlinear Froude-Krylov and hydrostatic pressure, which the linear RAO has not).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "seaway/analysis/load_raos.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

struct Swing {
  double lo = 1e300, hi = -1e300;
  double amplitude() const { return 0.5 * (hi - lo); }
};

// The extremes of a series over its last `span` seconds.
Swing lastSwing(const std::vector<double>& t, const std::vector<double>& x, double span) {
  Swing s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= t.back() - span) {
      s.lo = std::min(s.lo, x[i]);
      s.hi = std::max(s.hi, x[i]);
    }
  }
  return s;
}

TEST(HullGirderLoadsS175, RegularHeadSeasAgainstTheLoadRaos) {
  const auto cache =
      std::filesystem::temp_directory_path() / ("seaway_loads_cache_" + std::to_string(::getpid()));
  setenv("SEAWAY_CACHE_DIR", cache.c_str(), 1);
  const std::string file = test::sourcePath("resources/cases/s175_loads.yaml");
  const double w = 0.6;
  // The RAOs at 0.6 rad/s (a frequency of the case's panel method).
  const Case linear = loadCase(file);
  const analysis::CaseLoadRaos raos = analysis::caseLoadRaos(linear, {kPi});
  const analysis::LoadRaoPoint* at = nullptr;
  for (const analysis::LoadRaoPoint& p : raos.points)
    if (std::abs(p.omega - w) < 1e-9)
      at = &p;
  ASSERT_NE(at, nullptr);
  const std::size_t mid = 4;  // x = 0
  ASSERT_DOUBLE_EQ(raos.stations[mid], 0.0);
  const double a = 0.25;
  const Case c = loadCase(
      file, {"waves.height=" + std::to_string(2.0 * a) + " m",
             "waves.frequency=" + std::to_string(w) + " rad/s", "simulation.duration=220 s"});
  build::Run run(c);
  build::MemoryRecorder rec;
  ASSERT_EQ(run.execute(rec).reason, build::StopReason::kCompleted);
  const std::vector<double> t = rec.series("time_s");
  const double period = 2.0 * kPi / w;
  const double bending = lastSwing(t, rec.series("load_0m_My_kNm"), 5.0 * period).amplitude();
  const double shear = lastSwing(t, rec.series("load_35m_Qz_kN"), 5.0 * period).amplitude();
  const double bendingRao = std::abs(at->stations[mid][4]) * a / 1e3;
  const double shearRao = std::abs(at->stations[6][2]) * a / 1e3;
  std::printf(
      "amidships bending %.6g kN m against the RAO's %.6g (%.2f %%); shear at 35 m "
      "%.6g kN against %.6g (%.2f %%)\n",
      bending, bendingRao, 100.0 * (bending / bendingRao - 1.0), shear, shearRao,
      100.0 * (shear / shearRao - 1.0));
  EXPECT_REL_NEAR(bending, bendingRao, 0.03);
  EXPECT_REL_NEAR(shear, shearRao, 0.03);

  // A steep wave: sagging beyond hogging.
  const Case steep = loadCase(
      file, {"waves.height=8 m", "waves.frequency=0.6 rad/s", "simulation.duration=150 s"});
  build::Run big(steep);
  build::MemoryRecorder bigRec;
  ASSERT_EQ(big.execute(bigRec).reason, build::StopReason::kCompleted);
  const Swing s = lastSwing(bigRec.series("time_s"), bigRec.series("load_0m_My_kNm"), 5.0 * period);
  // The still-water moment is the mean's reference: the run's loads are the whole loads.
  const std::vector<double> still = rec.series("load_0m_My_kNm");
  const double mean =
      0.5 * (lastSwing(t, still, 5.0 * period).lo + lastSwing(t, still, 5.0 * period).hi);
  const double hog = s.hi - mean, sag = mean - s.lo;
  std::printf("4 m amplitude: hogging %.6g kN m, sagging %.6g kN m about %.6g (sag / hog %.3f)\n",
              hog, sag, mean, sag / hog);
  EXPECT_GT(sag, 1.05 * hog);
}

}  // namespace
}  // namespace seaway

namespace seaway {
namespace {

// Between the panel method's frequencies: the S175 sample (0.05 rad/s apart) in 41 m waves at
// 1.225 rad/s, the loads with the scattering interpolated slab by slab about each slab's
// middle against the same run with 1.225 rad/s among the frequencies (the interpolation
// exact there). Interpolating the parts' scattering about the origin put the bending 19 % off
// amidships and 42 % at -35 m here.
TEST(HullGirderLoadsS175, ShortWavesBetweenThePanelMethodsFrequencies) {
  const auto cache = std::filesystem::temp_directory_path() /
                     ("seaway_loads_cache_grid_" + std::to_string(::getpid()));
  setenv("SEAWAY_CACHE_DIR", cache.c_str(), 1);
  const std::string file = test::sourcePath("resources/cases/s175_loads.yaml");
  const double w = 1.225;
  std::string grid = "hydrodynamics.radiation.bem={omegas: [";
  for (int i = 0; i < 25; ++i) {
    const double o = 0.2 + 0.05 * i;
    grid += std::to_string(o) + ", ";
    if (std::abs(o - 1.2) < 1e-9)
      grid += std::to_string(w) + ", ";
  }
  grid.resize(grid.size() - 2);
  grid += "]}";
  const std::vector<std::string> sets = {"waves.height=1 m",
                                         "waves.frequency=" + std::to_string(w) + " rad/s",
                                         "simulation.duration=100 s"};
  std::vector<std::string> onGrid = sets;
  onGrid.push_back(grid);
  const double period = 2.0 * kPi / w;
  double between[3] = {}, on[3] = {};
  const char* names[3] = {"load_-35m_My_kNm", "load_0m_My_kNm", "load_35m_My_kNm"};
  for (int pass = 0; pass < 2; ++pass) {
    const Case c = loadCase(file, pass == 0 ? sets : onGrid);
    build::Run run(c);
    build::MemoryRecorder rec;
    ASSERT_EQ(run.execute(rec).reason, build::StopReason::kCompleted);
    const std::vector<double> t = rec.series("time_s");
    for (int k = 0; k < 3; ++k)
      (pass == 0 ? between : on)[k] = lastSwing(t, rec.series(names[k]), 5.0 * period).amplitude();
  }
  for (int k = 0; k < 3; ++k) {
    std::printf("%s: between the frequencies %.6g kN m, among them %.6g (%.2f %%)\n", names[k],
                between[k], on[k], 100.0 * (between[k] / on[k] - 1.0));
    EXPECT_REL_NEAR(between[k], on[k], 0.02) << names[k];
  }
  std::filesystem::remove_all(cache);
}

}  // namespace
}  // namespace seaway
