// seaway loads through the command line: the sample barge's loads (the hand calculation is
// in tests/verification/girder_loads_test.cpp), hogging and sagging on a wave, the CSV, and
// a mass distribution that does not agree with the ship refused with its key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const std::string kCase = std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/box_barge_loads.yaml";

class CliLoads : public ScratchFolderTest {};

// How often `what` stands in `text`.
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
    ++n;
  return n;
}

// The export's files: grid points, a PLOAD4 per element, the VTU's pressure.
void expectPressureFiles(const std::string& bdfPath, const std::string& vtuPath) {
  const std::string bdf = fileText(bdfPath);
  EXPECT_GT(count(bdf, "\nGRID*"), 100u) << bdfPath;
  EXPECT_EQ(count(bdf, "\nPLOAD4*"), count(bdf, "\nCQUAD4") + count(bdf, "\nCTRIA3")) << bdfPath;
  EXPECT_NE(fileText(vtuPath).find("Name=\"pressure\""), std::string::npos) << vtuPath;
}

TEST_F(CliLoads, StillWaterHoggingAndSagging) {
  const RunResult still = runSeaway("loads " + kCase + " --csv " + path("loads.csv"));
  ASSERT_EQ(still.status, 0) << still.output;
  EXPECT_NE(still.output.find("in still water"), std::string::npos) << still.output;
  const CsvTable t = readCsv(path("loads.csv"));
  ASSERT_EQ(t.rows.size(), 9u);
  // Amidships: no shear (symmetric), the cargo sags it (the hand calculation: -375,376 kN m).
  EXPECT_NEAR(t.number(4, "shear_kN"), 0.0, 1.0);
  EXPECT_REL_NEAR(t.number(4, "moment_kNm"), -375375.6, 0.005);
  const RunResult hog = runSeaway("loads " + kCase + " --wave 100,4 --json");
  const RunResult sag = runSeaway("loads " + kCase + " --wave 100,4,50 --json");
  ASSERT_EQ(hog.status, 0) << hog.output;
  ASSERT_EQ(sag.status, 0) << sag.output;
  auto moment0 = [](const std::string& json) {
    const auto at = json.find("\"x_m\": 0,");
    const auto m = json.find("\"moment_kNm\": ", at);
    return std::stod(json.substr(m + 14));
  };
  // A crest amidships takes the sagging moment towards hogging, a trough adds to it.
  EXPECT_GT(moment0(hog.output), t.number(4, "moment_kNm") + 150000.0) << hog.output;
  EXPECT_LT(moment0(sag.output), t.number(4, "moment_kNm") - 150000.0) << sag.output;
}

// The lightship as a weight curve (50 t/m all along: the same as the item it replaces).
TEST_F(CliLoads, AWeightCurveInPlaceOfAnItem) {
  const RunResult item = runSeaway("loads " + kCase + " --json");
  const RunResult curve = runSeaway(
      "loads " + kCase +
      " --set 'loads.weight_curve={points: [[-50 m, 50000], [0 m, 50000], [50 m, 50000]], z: 1 m}'"
      " --set 'loads.mass_items=[{name: cargo, mass: 5250 t, x: [-20 m, 20 m], z: 3 m}]' --json");
  ASSERT_EQ(item.status, 0) << item.output;
  ASSERT_EQ(curve.status, 0) << curve.output;
  // The same shear and moment at every station (to round-off: two segments sum what one item
  // held).
  auto values = [](const std::string& json, const std::string& key) {
    std::vector<double> v;
    for (auto at = json.find(key); at != std::string::npos; at = json.find(key, at + 1))
      v.push_back(std::stod(json.substr(at + key.size())));
    return v;
  };
  for (const char* key : {"\"moment_kNm\": ", "\"shear_kN\": "}) {
    const std::vector<double> a = values(item.output, key), b = values(curve.output, key);
    ASSERT_EQ(a.size(), 9u);
    ASSERT_EQ(b.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_NEAR(a[i], b[i], 1e-9 * 400000.0) << key << i;
  }
}

TEST_F(CliLoads, AMassDistributionThatIsNotTheShipsIsRefused) {
  const RunResult heavy = runSeaway("loads " + kCase + " --set 'loads.mass_items.1.mass=6000 t'");
  EXPECT_EQ(heavy.status, 2) << heavy.output;
  EXPECT_NE(heavy.output.find("loads.mass_items"), std::string::npos) << heavy.output;
  EXPECT_NE(heavy.output.find("0.5 %"), std::string::npos) << heavy.output;
  const RunResult aft = runSeaway("loads " + kCase + " --set 'loads.mass_items.1.x=[-40 m, 0 m]'");
  EXPECT_EQ(aft.status, 2) << aft.output;
  EXPECT_NE(aft.output.find("centre"), std::string::npos) << aft.output;
  // The CSV over the case it reads: refused, the case untouched.
  const std::string copy = write("case.yaml", fileText(kCase));
  const RunResult over = runSeaway("loads " + copy + " --csv " + copy);
  EXPECT_EQ(over.status, 2) << over.output;
  EXPECT_NE(over.output.find("refusing to write over it"), std::string::npos) << over.output;
  EXPECT_EQ(fileText(copy), fileText(kCase));
  const RunResult backwards = runSeaway(
      "loads " + kCase + " --set 'loads.weight_curve={points: [[0 m, 1000], [-5 m, 1000]]}'");
  EXPECT_EQ(backwards.status, 2) << backwards.output;
  EXPECT_NE(backwards.output.find("loads.weight_curve.points.1.0"), std::string::npos)
      << backwards.output;
  const RunResult none = runSeaway("loads " + kCase + " --set 'loads.stations=[]'");
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("loads.stations"), std::string::npos) << none.output;
}

// The hull pressure on the sagging wave for structural analysis: Nastran bulk data and a VTU
// of the case's hull, the balance line (the mapped load against the ship's weight and centre
// of gravity; the verification is tests/verification/fe_export_test.cpp), and outputs that would
// overwrite an input or each other refused.
TEST_F(CliLoads, PressureForStructuralAnalysis) {
  const RunResult r = runSeaway("loads " + kCase + " --wave 100,4,50 --nastran " + path("sag.bdf") +
                                " --vtu " + path("sag.vtu"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto at = r.output.find("balance of the mapped pressure");
  ASSERT_NE(at, std::string::npos) << r.output;
  // The three percentages of the balance line (vertical force against the weight, force and
  // moment against the hull's resultant).
  std::vector<double> percent;
  const auto from = r.output.find("vertical force", at);
  for (auto p = r.output.find(" (", from); p != std::string::npos; p = r.output.find(" (", p + 1)) {
    const auto close = r.output.find(" %", p);
    if (close == std::string::npos)
      break;
    percent.push_back(std::stod(r.output.substr(p + 2, close - p - 2)));
  }
  ASSERT_EQ(percent.size(), 3u) << r.output;
  for (double p : percent)
    EXPECT_LT(std::abs(p), 0.5) << r.output;
  expectPressureFiles(path("sag.bdf"), path("sag.vtu"));
  // Over the case, over each other, a structural mesh that is not there.
  const std::string copy = write("case.yaml", fileText(kCase));
  const RunResult over = runSeaway("loads " + copy + " --nastran " + copy);
  EXPECT_EQ(over.status, 2) << over.output;
  EXPECT_NE(over.output.find("refusing to write over it"), std::string::npos) << over.output;
  EXPECT_EQ(fileText(copy), fileText(kCase));
  const RunResult same =
      runSeaway("loads " + kCase + " --nastran " + path("a.out") + " --vtu " + path("a.out"));
  EXPECT_EQ(same.status, 2) << same.output;
  EXPECT_NE(same.output.find("--vtu"), std::string::npos) << same.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  // A structural mesh that covers one triangle of the hull: written, with the warning.
  const std::string patch = write("patch.obj", "v 0 0 -5\nv 1 0 -5\nv 0 1 -5\nf 1 3 2\n");
  const RunResult part =
      runSeaway("loads " + kCase + " --structure " + patch + " --nastran " + path("patch.bdf"));
  EXPECT_EQ(part.status, 0) << part.output;
  EXPECT_NE(part.output.find("warning: the mapped load is not the hull's"), std::string::npos)
      << part.output;
  // A vertex beyond double range: refused, naming the file, nothing written.
  const std::string huge = write("huge.obj", "v 0 0 -1\nv 1e400 0 -1\nv 0 1 -1\nf 1 2 3\n");
  const RunResult bad =
      runSeaway("loads " + kCase + " --structure " + huge + " --nastran " + path("huge.bdf"));
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("huge.obj"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(path("huge.bdf")));
  const RunResult missing = runSeaway("loads " + kCase + " --structure " + path("none.stl") +
                                      " --nastran " + path("b.bdf"));
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("none.stl"), std::string::npos) << missing.output;
}

// The pressure at an instant of a run (--at): the barge free in bow seas with the panel method,
// its total pressure (hydrostatic and Froude-Krylov on the instantaneous wetted hull, the
// panels' radiation and diffraction) at the row of the largest vertical bending moment amidships
// mapped onto the hull: the mapped load balances the hull's resultant within 0.5 % of the
// weight (and of weight x length for the moment), the Nastran file has a PLOAD4 per element.
TEST_F(CliLoads, PressureAtAnInstantOfTheRun) {
  setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  const std::string c = write("barge.yaml", R"(name: barge_at_instant
ship:
  hull: {generate: "box:60,12,4,8", panels: 600}
  kg: 4 m
  gyradius: [5 m, 17.6777 m, 17.6777 m]
waves: {type: irregular, spectrum: jonswap, hs: 3 m, tp: 7 s, heading: 150 deg, components: 40}
hydrodynamics:
  level: body-nonlinear-fk
  radiation: {bem: {omegas: [0.3, 0.6, 0.9, 1.2, 1.5, 2.0], heading_step: 30 deg}}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 30 s, dt: 0.05 s, wave_ramp: 10 s}
output: {every: 0.1 s}
loads:
  time_series: true
  stations: [0 m]
  neutral_axis: 0 m
  mass_items:
    - {name: ship, mass: 2952 t, x: [-30 m, 30 m], roll_radius: 5 m}
)");
  const RunResult r = runSeaway("loads " + c + " --at max:load_0m_My_kNm --nastran " +
                                path("at.bdf") + " --vtu " + path("at.vtu"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("the largest |load_0m_My_kNm|"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("radiation and diffraction pressure"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const auto at = r.output.find("balance of the mapped pressure");
  ASSERT_NE(at, std::string::npos) << r.output;
  std::vector<double> percent;
  for (auto p = r.output.find(": force ", at); p != std::string::npos;
       p = r.output.find("moment ", p + 1)) {
    const auto close = r.output.find(" %", p);
    if (close == std::string::npos)
      break;
    const auto start = r.output.find_last_of(' ', close - 1);
    percent.push_back(std::stod(r.output.substr(start + 1, close - start - 1)));
  }
  ASSERT_EQ(percent.size(), 2u) << r.output;
  for (double p : percent)
    EXPECT_LT(std::abs(p), 0.5) << r.output;
  expectPressureFiles(path("at.bdf"), path("at.vtu"));
  // An instant given as a time; refusals.
  const RunResult t = runSeaway("loads " + c + " --at 12.5 --vtu " + path("t.vtu"));
  ASSERT_EQ(t.status, 0) << t.output;
  EXPECT_NE(t.output.find("t = 12.5 s"), std::string::npos) << t.output;
  for (const std::string& bad :
       {std::string(" --at 31 --vtu ") + path("x.vtu"), " --at max:nothing --vtu " + path("x.vtu"),
        " --at soon --vtu " + path("x.vtu"), " --at 10 --wave 60,2 --vtu " + path("x.vtu"),
        std::string(" --at 10")}) {
    const RunResult b = runSeaway("loads " + c + bad);
    EXPECT_EQ(b.status, 2) << bad << ": " << b.output;
  }
  EXPECT_FALSE(std::filesystem::exists(path("x.vtu")));
  const RunResult linear = runSeaway("loads " + c + " --at 10 --vtu " + path("x.vtu") +
                                     " --set hydrodynamics.level=body-linear");
  EXPECT_EQ(linear.status, 2) << linear.output;
  EXPECT_NE(linear.output.find("hydrodynamics.level"), std::string::npos) << linear.output;
}

}  // namespace
}  // namespace seaway::test
