// Statistics of a run over a window against closed forms of sampled sinusoids: roll
// A sin(w t) has RMS A / sqrt 2 and significant amplitude 2 sigma = sqrt 2 A; a fin angle
// D sin(w t) has the largest rate D w; a mass pushed with F cos(w t) at velocity V cos(w t)
// has mean absolute power F V / 2.

#include "seaway/analysis/run_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "seaway/error.h"

namespace seaway::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RunStatistics, SinusoidsOverAWindowGiveTheirClosedForms) {
  const std::vector<std::string> columns = {"time_s", "roll_deg", "fin_deg", "mass_force_n",
                                            "mass_velocity_m_s"};
  const double w = 2.0 * kPi / 10.0, dt = 0.01;
  std::vector<std::vector<double>> rows;
  for (int i = 0; i <= 20000; ++i) {
    const double t = i * dt;
    // A 30 deg initial transient before t = 100 s that the window leaves out.
    const double roll = t < 100.0 ? 30.0 : 5.0 * std::sin(w * t);
    rows.push_back(
        {t, roll, 12.0 * std::sin(w * t), 2000.0 * std::cos(w * t), 0.5 * std::cos(w * t)});
  }
  const RunStatistics all = runStatistics(columns, rows, 0.0);
  EXPECT_DOUBLE_EQ(all.maxRoll, 30.0);
  const RunStatistics s = runStatistics(columns, rows, 100.0);
  EXPECT_EQ(s.samples, 10001);
  EXPECT_NEAR(s.maxRoll, 5.0, 1e-3);
  EXPECT_NEAR(s.rmsRoll, 5.0 / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(s.significantRoll, std::sqrt(2.0) * 5.0, 4e-3);
  ASSERT_TRUE(s.maxFin && s.maxFinRate);
  EXPECT_NEAR(*s.maxFin, 12.0, 1e-3);
  EXPECT_NEAR(*s.maxFinRate, 12.0 * w, 1e-3 * 12.0 * w);
  EXPECT_FALSE(s.maxRudder.has_value());
  EXPECT_FALSE(s.maxTankAngle.has_value());
  ASSERT_TRUE(s.meanMassPower);
  EXPECT_NEAR(*s.meanMassPower, 2000.0 * 0.5 / 2.0, 1.0);
  EXPECT_NEAR(*reductionPercent(2.0, 8.0), 75.0, 1e-12);
  EXPECT_FALSE(reductionPercent(2.0, 0.0).has_value());
}

TEST(RunStatistics, AWindowPastTheEndIsEmptyAndMissingColumnsAreAnInputError) {
  const std::vector<std::vector<double>> rows = {{0.0, 1.0}, {1.0, 2.0}};
  EXPECT_EQ(runStatistics({"time_s", "roll_deg"}, rows, 5.0).samples, 0);
  EXPECT_THROW(runStatistics({"time_s", "pitch_deg"}, rows, 0.0), InputError);
  EXPECT_THROW(runStatistics({"time_s", "roll_deg"}, rows, NAN), InputError);
}

}  // namespace
}  // namespace seaway::analysis
