// seaway ikeda, the roll damping of seaway rao at the response amplitude, and the Ikeda
// estimate's components and validity warnings in a run's summary.json, through the real
// executable.

#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const char* kBox = R"(name: box_ikeda
ship:
  hull: {generate: "box:100,20,5,10", panels: 400}
  kg: 6 m
  gyradius: [7 m, 25 m, 25 m]
waves: {type: regular, height: 1 m, period: 9 s, heading: 90 deg}
damping: {roll: {ikeda: true}}
simulation: {duration: 4 s}
)";

// A Cb = 1 box lies outside the simplified formula's range: the run's summary.json carries
// the warnings, and the regression's negative eddy term is refused (set to zero).
TEST_F(ScratchFolderTest, RunSummaryHasTheIkedaComponentsAndWarnings) {
  const std::string c = write("box.yaml", kBox);
  RunResult r = runSeaway("run " + c + " --quiet --out " + path("out") + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: Cb = 1 is outside"), std::string::npos) << r.output;
  const std::string json = fileText(path("out/summary.json"));
  EXPECT_NE(json.find("\"warnings\": [\"Cb = 1 is outside"), std::string::npos) << json;
  EXPECT_NE(json.find("\"components_nms\": {\"friction\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"eddy\": 0,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"method\": \"simplified\""), std::string::npos) << json;
}

TEST_F(ScratchFolderTest, IkedaCommandGivesTheComponentsOfBothMethods) {
  const std::string c = write("box.yaml", kBox);
  RunResult r = runSeaway("ikeda " + c + " --amplitudes 5,10 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("simplified method"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bilge_keel"), std::string::npos) << r.output;
  r = runSeaway("ikeda " + c + " --method original --json --speed 5kn");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"method\": \"original\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"speed_m_s\": 2.57"), std::string::npos) << r.output;
  // The sharp-cornered box's eddy damping by Ikeda's sections is large (about a tenth of
  // critical at 10 deg).
  const std::size_t at = r.output.find("\"zeta\": ");
  ASSERT_NE(at, std::string::npos);
  const double zeta = std::stod(r.output.substr(at + 9));
  EXPECT_GT(zeta, 0.05);
  EXPECT_LT(zeta, 0.3);
  r = runSeaway("ikeda " + c + " --method exact 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--method"), std::string::npos) << r.output;
  r = runSeaway("ikeda " + c + " --amplitudes 0 2>&1");
  EXPECT_EQ(r.status, 2);
}

// seaway rao linearises the viscous roll damping at the response: a larger wave amplitude
// gives a smaller roll RAO at resonance, and the damping used is a column.
TEST_F(ScratchFolderTest, RaoRollDampingDependsOnTheWaveAmplitude) {
  setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  std::string text = kBox;
  text +=
      "hydrodynamics:\n  level: body-linear\n  radiation: {bem: {omegas: [0.5, 0.7, 0.75, "
      "0.8, 0.85, 0.9, 1.1], heading_step: 45 deg}}\n";
  text.replace(text.find("simulation: {duration: 4 s}"), 27,
               "simulation: {dofs: [sway, heave, roll]}");
  // The original method: the box's eddy damping grows with the amplitude.
  text.replace(text.find("ikeda: true"), 11, "ikeda: {method: original}");
  const std::string c = write("box.yaml", text);
  double peak[2] = {0.0, 0.0};
  const char* amplitude[2] = {"0.2m", "2m"};
  for (int i = 0; i < 2; ++i) {
    const RunResult r = runSeaway("rao " + c + " --headings 90 --wave-amplitude " + amplitude[i] +
                                  " --out " + path("rao.csv") + " 2>&1");
    ASSERT_EQ(r.status, 0) << r.output;
    const CsvTable t = readCsv(path("rao.csv"));
    for (std::size_t row = 0; row < t.rows.size(); ++row) {
      peak[i] = std::max(peak[i], t.number(row, "roll_deg_per_m"));
      EXPECT_GT(t.number(row, "roll_damping_nms"), 0.0);
    }
  }
  EXPECT_LT(peak[1], peak[0]);
  const RunResult bad = runSeaway("rao " + c + " --wave-amplitude -1 2>&1");
  EXPECT_EQ(bad.status, 2) << bad.output;
}

}  // namespace
}  // namespace seaway::test
