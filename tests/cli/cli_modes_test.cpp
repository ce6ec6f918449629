// seaway modes through the real executable: the hull girder's natural modes of a uniform box
// barge (the table, --json, --csv), the S175 sample, and the refusals (exit status 2 naming
// the key). The modes themselves are checked in tests/verification/hull_beam_test.cpp and
// hull_modes_test.cpp.

#include <cmath>
#include <cstdlib>
#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const char* kBarge = R"(name: barge_modes
ship:
  hull: {generate: "box:60,12,4,8", panels: 500}
  kg: 4 m
  gyradius: [5 m, 17.6777 m, 17.6777 m]
loads:
  stations: [0 m]
  neutral_axis: 0 m
  mass_items:
    - {name: ship, mass: 2952 t, x: [-30 m, 30 m], roll_radius: 5 m}
  elastic:
    stiffness: [[0 m, 1.4e10, 1.0e12, 5.0e10, 1.0e12]]
    modes: 2
)";

class CliModes : public ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  }
};

TEST_F(CliModes, ModesOfABoxBarge) {
  const std::string c = write("barge.yaml", kBarge);
  const RunResult r = runSeaway("modes " + c + " --csv " + path("modes.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("vertical     2-node"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("horizontal   3-node"), std::string::npos) << r.output;
  // The dry 2-node frequency of the uniform beam, Euler's (shear a hundred times stiffer):
  // 4.730^2 sqrt(EI / (m L^4)) = 3.4566 rad/s; the json has it in Hz.
  const RunResult j = runSeaway("modes " + c + " --json");
  ASSERT_EQ(j.status, 0) << j.output;
  const auto at = j.output.find("\"dry_hz\": ");
  ASSERT_NE(at, std::string::npos) << j.output;
  const double dryHz = std::stod(j.output.substr(at + 10));
  const double euler =
      4.73004074 * 4.73004074 * std::sqrt(1.4e10 / (2952e3 / 60.0 * std::pow(60.0, 4)));
  EXPECT_NEAR(dryHz * 2 * M_PI / euler, 1.0, 0.01);
  const auto wat = j.output.find("\"wet_hz\": ");
  ASSERT_NE(wat, std::string::npos) << j.output;
  EXPECT_LT(std::stod(j.output.substr(wat + 10)), dryHz);
  const CsvTable t = readCsv(path("modes.csv"));
  ASSERT_EQ(t.rows.size(), 121u);  // the nodes of 120 elements
  for (const char* col : {"x_m", "vertical_2node_w_m", "vertical_2node_M_kNm", "vertical_3node_w_m",
                          "horizontal_2node_w_m", "horizontal_3node_M_kNm"})
    EXPECT_GE(t.column(col), 0) << col;
  EXPECT_NEAR(t.number(0, "x_m"), -30.0, 1e-9);
  EXPECT_NEAR(std::abs(t.number(0, "vertical_2node_w_m")), 1.0, 0.02);
  // The 2-node mode's moment: zero at the free ends, largest amidships.
  EXPECT_LT(std::abs(t.number(0, "vertical_2node_M_kNm")),
            0.05 * std::abs(t.number(60, "vertical_2node_M_kNm")));
}

TEST_F(CliModes, TheS175Sample) {
  const RunResult r =
      runSeaway("modes " + sourcePath("resources/cases/s175_elastic.yaml") + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"wet\": true"), std::string::npos) << r.output;
}

TEST_F(CliModes, Refusals) {
  // No elastic section.
  std::string text = kBarge;
  text = text.substr(0, text.find("  elastic:"));
  const RunResult none = runSeaway("modes " + write("plain.yaml", text));
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("loads.elastic"), std::string::npos) << none.output;
  // A stiffness that is not positive, rows out of order, a nonsense damping.
  for (const std::string& bad :
       {std::string("stiffness: [[0 m, -1.0e10, 1.0e12, 5.0e10, 1.0e12]]"),
        std::string("stiffness: [[0 m, 1e10, 1e12, 5e10, 1e12], [0 m, 1e10, 1e12, 5e10, 1e12]]"),
        std::string("stiffness: [[0 m, 1e10, 1e12]]")}) {
    std::string t = kBarge;
    t.replace(t.find("stiffness: [[0 m, 1.4e10, 1.0e12, 5.0e10, 1.0e12]]"), 50, bad);
    const RunResult r = runSeaway("modes " + write("bad.yaml", t));
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find("loads.elastic.stiffness"), std::string::npos) << r.output;
  }
  const RunResult damping =
      runSeaway("modes " + write("barge.yaml", kBarge) + " --set loads.elastic.damping=1.5");
  EXPECT_EQ(damping.status, 2) << damping.output;
  EXPECT_NE(damping.output.find("loads.elastic.damping"), std::string::npos) << damping.output;
  // The CSV may not overwrite the case.
  const std::string c = write("barge.yaml", kBarge);
  const RunResult over = runSeaway("modes " + c + " --csv " + c);
  EXPECT_EQ(over.status, 2) << over.output;
  EXPECT_NE(fileText(c).find("elastic"), std::string::npos);
}

}  // namespace
}  // namespace seaway::test
