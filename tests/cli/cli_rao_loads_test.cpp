// seaway rao --loads through the real executable: the hull-girder load RAOs of a box barge at
// its stations, the closure line, the warning for a mass distribution whose inertia is not the
// ship's, and the refusals (exit status 2 naming the key). The loads themselves are checked in
// tests/verification/load_raos_test.cpp.

#include <cmath>
#include <cstdlib>
#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

// kxx = the item's roll radius 5 m; kyy = kzz = sqrt(60^2 / 12 + 5^2 / 2) = 17.6777 m.
const char* kBarge = R"(name: barge_loads
ship:
  hull: {generate: "box:60,12,4,8", panels: 500}
  kg: 4 m
  gyradius: [5 m, 17.6777 m, 17.6777 m]
waves: {type: regular, height: 1 m, period: 7 s, heading: 150 deg}
hydrodynamics:
  radiation: {bem: {omegas: [0.4, 0.7, 1.0, 1.3], heading_step: 30 deg}}
damping:
  roll: {linear: 0.05 critical}
loads:
  stations: [-15 m, 0 m, 15 m]
  neutral_axis: 0 m
  mass_items:
    - {name: ship, mass: 2952 t, x: [-30 m, 30 m], roll_radius: 5 m}
)";

class CliRaoLoads : public ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  }
};

double closureOf(const std::string& output) {
  const auto at = output.find("closure past the bow: ");
  return at == std::string::npos ? 1e9 : std::stod(output.substr(at + 22));
}

TEST_F(CliRaoLoads, LoadRaosOfABoxBarge) {
  const std::string c = write("barge.yaml", kBarge);
  const RunResult r = runSeaway("rao " + c + " --out " + path("rao.csv") + " --loads " +
                                path("loads.csv") + " --headings 150,180");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_LT(closureOf(r.output), 0.01) << r.output;  // per cent
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const CsvTable motions = readCsv(path("rao.csv"));
  const CsvTable t = readCsv(path("loads.csv"));
  ASSERT_EQ(motions.rows.size(), 8u);  // 4 frequencies x 2 headings
  ASSERT_EQ(t.rows.size(), 24u);       // and 3 stations
  for (const char* col :
       {"axial_force_kN_per_m", "horizontal_shear_kN_per_m", "vertical_shear_kN_per_m",
        "torsion_kNm_per_m", "vertical_bending_kNm_per_m", "horizontal_bending_kNm_per_m",
        "vertical_bending_kNm_phase_deg"})
    EXPECT_NO_THROW(t.number(0, col)) << col;
  EXPECT_DOUBLE_EQ(t.number(1, "x_m"), 0.0);
  EXPECT_DOUBLE_EQ(t.number(12, "heading_deg"), 180.0);
  // Amidships in head seas: vertical bending, and no horizontal loads (the barge is symmetric).
  double vbm = 0.0;
  for (std::size_t i = 12; i < 24; ++i) {
    if (t.number(i, "x_m") != 0.0)
      continue;
    vbm = std::max(vbm, t.number(i, "vertical_bending_kNm_per_m"));
    EXPECT_LT(t.number(i, "horizontal_bending_kNm_per_m"),
              1e-6 * t.number(i, "vertical_bending_kNm_per_m") + 1e-6);
  }
  EXPECT_GT(vbm, 1000.0);
}

// The sample S175 with its weight curve: the loads close within 0.5 % in head and bow seas
// (doc/loads.md: 0.19 % in head seas, the clipped hull's restoring against the wetted mesh's).
TEST_F(CliRaoLoads, TheS175SampleCloses) {
  const std::string sample = std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/s175_loads.yaml";
  const RunResult r = runSeaway("rao " + sample + " --loads " + path("loads.csv") +
                                " --headings 180,150 --out " + path("rao.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_LT(closureOf(r.output), 0.5) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const CsvTable t = readCsv(path("loads.csv"));
  ASSERT_EQ(t.rows.size(), 2u * 25u * 9u);
  // Head seas amidships (station 4 of 9): the vertical bending peaks near lambda = L.
  double peak = 0.0, at = 0.0;
  for (std::size_t i = 4; i < 25 * 9; i += 9) {
    if (t.number(i, "vertical_bending_kNm_per_m") > peak) {
      peak = t.number(i, "vertical_bending_kNm_per_m");
      at = t.number(i, "omega_rad_s");
    }
  }
  EXPECT_NEAR(at, 0.6, 0.051);
  EXPECT_GT(peak, 5e4);
}

TEST_F(CliRaoLoads, AMassDistributionThatIsNotTheShipsIsFlagged) {
  const std::string c = write("barge.yaml", kBarge);
  const RunResult r =
      runSeaway("rao " + c + " --loads " + path("loads.csv") +
                " --set 'ship.gyradius=[5 m, 15 m, 15 m]' --out " + path("rao.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: the mass items' radii of gyration"), std::string::npos)
      << r.output;
  EXPECT_GT(closureOf(r.output), 1.0) << r.output;
}

TEST_F(CliRaoLoads, Refusals) {
  const std::string c = write("barge.yaml", kBarge);
  struct Case {
    std::string args, key;
  };
  const Case cases[] = {
      {"--set ship.speed=5kn", "ship.speed"},
      {"--set 'hydrodynamics.added_mass={diagonal: [1e5, 1e5, 1e5, 0, 0, 0]}'", "hydrodynamics"},
      {"--set 'loads.mass_items=[{name: ship, mass: 2000 t, x: [-30 m, 30 m]}]'",
       "loads.mass_items"},
  };
  for (const Case& k : cases) {
    const RunResult r = runSeaway("rao " + c + " --loads " + path("loads.csv") + " " + k.args);
    EXPECT_EQ(r.status, 2) << k.args << "\n" << r.output;
    EXPECT_NE(r.output.find(k.key), std::string::npos) << k.args << "\n" << r.output;
  }
  // A case without a loads section, or without the panel method.
  const std::string sample =
      std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/box_barge_loads.yaml";
  RunResult r = runSeaway("rao " + sample + " --loads " + path("loads.csv"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("hydrodynamics.radiation"), std::string::npos) << r.output;
  const std::string bare =
      write("bare.yaml", std::string(kBarge).substr(0, std::string(kBarge).find("loads:")));
  r = runSeaway("rao " + bare + " --loads " + path("loads.csv"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("loads"), std::string::npos) << r.output;
  // The loads over the motions' file, or over the case.
  r = runSeaway("rao " + c + " --loads " + path("x.csv") + " --out " + path("x.csv"));
  EXPECT_EQ(r.status, 2) << r.output;
  r = runSeaway("rao " + c + " --loads " + c);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(fileText(c).find("loads:"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path("loads.csv")));
}

}  // namespace
}  // namespace seaway::test
