// seaway rao through the real executable: RAOs of a box barge from its panel-method
// coefficients, and the clear errors.

#include <cmath>
#include <cstdlib>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const char* kBarge = R"(name: barge
ship:
  hull: {generate: "box:60,12,4,8", panels: 300}
  kg: 4 m
  gyradius: [4 m, 17 m, 17 m]
waves: {type: regular, height: 1 m, period: 8 s, heading: 180 deg}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omegas: [0.1, 0.3, 0.5, 0.7, 0.9, 1.1, 1.3, 1.5], heading_step: 45 deg}}
simulation: {dofs: [heave, pitch]}
)";

TEST_F(ScratchFolderTest, RaoOfABoxBarge) {
  setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  const std::string c = write("barge.yaml", kBarge);
  const std::string out = path("rao.csv");
  const RunResult r = runSeaway("rao " + c + " --headings 180,90 --out " + out + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("panel method"), std::string::npos) << r.output;
  const CsvTable t = readCsv(out);
  ASSERT_EQ(t.rows.size(), 16u);  // 8 frequencies x 2 headings
  // Long waves: the barge follows the surface (heave RAO near 1); short waves: far less.
  EXPECT_NEAR(t.number(0, "heave_m_per_m"), 1.0, 0.03);
  EXPECT_LT(t.number(7, "heave_m_per_m"), 0.5);
  EXPECT_DOUBLE_EQ(t.number(0, "heading_deg"), 180.0);
  EXPECT_DOUBLE_EQ(t.number(8, "heading_deg"), 90.0);
  EXPECT_DOUBLE_EQ(t.number(1, "omega_rad_s"), 0.3);
  // Locked DOFs stay zero.
  EXPECT_DOUBLE_EQ(t.number(3, "roll_deg_per_m"), 0.0);
}

// The same barge from WAMIT files written by seaway bem (hydrodynamics.radiation: {wamit:
// PREFIX}) gives the RAOs of the panel method to the files' precision.
TEST_F(ScratchFolderTest, RaoFromWamitFilesMatchesThePanelMethod) {
  setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  RunResult r = runSeaway(
      "bem --hull box:60,12,4,8@300 --omega 0.1,0.3,0.5,0.7,0.9,1.1,1.3,1.5 "
      "--headings 0,45,90,135,180,225,270,315 --lid --out " +
      path("box") + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string text = kBarge;
  const std::size_t at = text.find("  radiation:");
  text = text.substr(0, at) + "  radiation: {wamit: box}\n" + text.substr(text.find('\n', at) + 1);
  const std::string fromFiles = write("wamit.yaml", text);
  const std::string fromBem = write("barge.yaml", kBarge);
  r = runSeaway("rao " + fromFiles + " --headings 180,135 --out " + path("a.csv") + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("WAMIT"), std::string::npos) << r.output;
  r = runSeaway("rao " + fromBem + " --headings 180,135 --out " + path("b.csv") + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  const CsvTable a = readCsv(path("a.csv")), b = readCsv(path("b.csv"));
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    for (const char* col : {"heave_m_per_m", "pitch_deg_per_m"})
      EXPECT_NEAR(a.number(i, col), b.number(i, col), 1e-5 * (1.0 + std::abs(b.number(i, col))))
          << col << " row " << i;
  }
}

TEST_F(ScratchFolderTest, RaoErrors) {
  setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  std::string text = kBarge;
  const std::string plain = write("plain.yaml", text.substr(0, text.find("  radiation")) +
                                                    "simulation: {dofs: [heave, pitch]}\n");
  RunResult r = runSeaway("rao " + plain + " 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("hydrodynamics.radiation"), std::string::npos) << r.output;
  const std::string c = write("barge.yaml", kBarge);
  r = runSeaway("rao " + c + " --headings 1x0 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--headings"), std::string::npos) << r.output;
  const std::string bad = write(
      "bad.yaml", std::string(kBarge).replace(std::string(kBarge).find("0.3, 0.5"), 8, "0.5, 0.3"));
  r = runSeaway("rao " + bad + " 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("ascending"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace seaway::test
