// seaway roll1dof through the real executable: the verdict on both sides of the damped Mathieu
// boundary (h_c = 4 zeta to first order at we = 2 w0; analysis/roll1dof_test.cpp has the
// Floquet-computed boundary), the CSV, the JSON, and exit status 2 for bad input.

#include <filesystem>
#include <fstream>
#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

class CliRoll1Dof : public ScratchFolderTest {};

TEST_F(CliRoll1Dof, VerdictCsvAndJson) {
  // T0 = 10 s, TE = 5 s, zeta = 0.05: h_c = 0.2 m on GM0 = 1 m.
  const std::string base = "roll1dof --period 10 --gm 1m --gm-period 5s --damping 5% ";
  const auto below = runSeaway(base + "--gm-amplitude 0.17 --duration 3000");
  ASSERT_EQ(below.status, 0) << below.output;
  EXPECT_NE(below.output.find("roll decays"), std::string::npos) << below.output;
  const auto above =
      runSeaway(base + "--gm-amplitude 0.23 --duration 3000 --json --out " + path("above.csv"));
  ASSERT_EQ(above.status, 0) << above.output;
  EXPECT_NE(above.output.find("\"verdict\": \"capsizes\""), std::string::npos) << above.output;
  std::ifstream csv(path("above.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,roll_deg,roll_rate_deg_s,gm_m");
  std::string first;
  std::getline(csv, first);
  EXPECT_EQ(first.rfind("0.000000,5,0,1.23", 0), 0u) << first;
  // A sine arm limits the same excitation to a steady roll.
  const auto steady = runSeaway(base + "--gm-amplitude 0.3 --restoring sine");
  ASSERT_EQ(steady.status, 0) << steady.output;
  EXPECT_NE(steady.output.find("roll steady"), std::string::npos) << steady.output;
}

TEST_F(CliRoll1Dof, BadInputIsStatus2NamingTheOption) {
  const auto noGm = runSeaway("roll1dof --period 10");
  EXPECT_EQ(noGm.status, 2);
  EXPECT_NE(noGm.output.find("--gm"), std::string::npos) << noGm.output;
  const auto noPeriod = runSeaway("roll1dof --period 10 --gm 1 --gm-amplitude 0.2");
  EXPECT_EQ(noPeriod.status, 2);
  EXPECT_NE(noPeriod.output.find("--gm-period"), std::string::npos) << noPeriod.output;
  const auto dt = runSeaway("roll1dof --period 10 --gm 1 --dt 2");
  EXPECT_EQ(dt.status, 2);
  EXPECT_NE(dt.output.find("--dt"), std::string::npos) << dt.output;
  EXPECT_EQ(runSeaway("roll1dof --period 10 --gm 1 --restoring cubic").status, 2);
  EXPECT_EQ(runSeaway("roll1dof --period 10 --gm 1 --gm-period 5 --gm-amplitude 1 ft/s").status, 2);
  std::ofstream(path("gz.csv")) << "heel_deg,gz_m\n0,0\n10,x\n";
  const auto table = runSeaway("roll1dof --period 10 --gm 1 --gz-table " + path("gz.csv"));
  EXPECT_EQ(table.status, 2);
  EXPECT_NE(table.output.find("gz.csv"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("3"), std::string::npos) << table.output;  // the line
  // The output may not overwrite the table it reads.
  std::ofstream(path("good.csv")) << "0,0\n10,0.17\n40,0.5\n80,0\n";
  const auto over = runSeaway("roll1dof --period 10 --gm 1 --gz-table " + path("good.csv") +
                              " --out " + path("good.csv"));
  EXPECT_EQ(over.status, 2) << over.output;
}

}  // namespace
}  // namespace seaway::test
