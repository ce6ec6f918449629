// A controller brought as an FMU through the command line: the sample case
// resources/cases/stabilisers_s175_fmu_fins.yaml with the test suite's PD FMU, an FMU that
// aborts in its own process (exit 1, the record and summary written, "failed"), and a broken
// FMU (exit 2 naming the case file, line and key).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const std::string kCase =
    std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/stabilisers_s175_fmu_fins.yaml";
const std::string kFmu = std::string(SEAWAY_TEST_FMU_DIR) + "/seaway_pd_roll.fmu";

class CliFmu : public ScratchFolderTest {};

TEST_F(CliFmu, TheSampleCaseRunsWithTheFmuOnTheFins) {
  const RunResult r = runSeaway("run " + kCase + " --quiet --set simulation.duration=100 --set " +
                                "control.1.file=" + kFmu + " --out " + path("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  const CsvTable t = readCsv(path("out/timeseries.csv"));
  ASSERT_GT(t.rows.size(), 150u);
  double most = 0.0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    // The fins follow the FMU's held output (rad; the command column is in degrees).
    EXPECT_NEAR(t.number(i, "fin_command_deg"),
                std::clamp(t.number(i, "fin_pd_delta") * 180.0 / 3.141592653589793, -25.0, 25.0),
                1e-6);
    most = std::max(most, std::abs(t.number(i, "fin_pd_delta")));
  }
  EXPECT_GT(most, 1e-3);
}

TEST_F(CliFmu, AnAbortInAnIsolatedFmuEndsTheRunAsFailedWithTheRecord) {
  const RunResult r =
      runSeaway("run " + kCase + " --quiet --set control.1.file=" + kFmu +
                " --set control.1.isolate=true --set 'control.1.parameters={kp: 0.5, kd: 4, "
                "abort_at: 25}' --out " +
                path("out"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("signal 6"), std::string::npos) << r.output;
  const std::string summary = readText(path("out/summary.json"));
  EXPECT_NE(summary.find("\"stop_reason\": \"failed\""), std::string::npos) << summary;
  const CsvTable t = readCsv(path("out/timeseries.csv"));
  ASSERT_FALSE(t.rows.empty());
  EXPECT_NEAR(t.number(t.rows.size() - 1, "time_s"), 25.0, 0.6);
}

TEST_F(CliFmu, ABrokenFmuIsExitTwoNamingTheEntry) {
  const std::string broken = write("broken.fmu", "PK\x03\x04 not really a zip");
  const RunResult r = runSeaway("run " + kCase + " --quiet --set control.1.file=" + broken +
                                " --out " + path("out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("stabilisers_s175_fmu_fins.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'control.1'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not a readable FMU"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace seaway::test
